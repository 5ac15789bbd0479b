// The campaign end to end, on small budgets: clean on our implementations with the Robust kernel,
// findings (shrunk, saved, reported) for implementations that are wrong in each way there is.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "core/io.h"
#include "fuzz/campaign.h"
#include "fuzz/decode.h"
#include "fuzz/generators.h"
#include "fuzz/mutator.h"
#include "fuzz/pslg_mutator.h"
#include "fuzz/report.h"
#include "oracle/exact.h"

using namespace circumspect;
using namespace circumspect::fuzz;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() /
                 ("circumspect-campaign-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The CGAL peer, wrong on purpose in one way each, as subjects the registry does not know.
Implementation broken(const std::string& name, std::function<void(const Input&, Mesh&)> spoil) {
  const Implementation* cgal = find_implementation("cgal");
  return Implementation{name, ImplKind::dt, "deliberately broken", [cgal, spoil](const Input& in,
                                                                                  const Options& o) {
                          Mesh m = cgal->triangulate(in, o);
                          spoil(in, m);
                          return m;
                        }};
}

// Whether the origin is one of the points (-0.0 counts: it equals 0.0).
bool has_point_at_origin(const Input& in) {
  return std::any_of(in.points.begin(), in.points.end(),
                     [](const Point& p) { return p.x == 0 && p.y == 0; });
}

}  // namespace

TEST_CASE("campaign: subjects know what to certify and what to compare with", "[campaign]") {
  Subject dnc = make_subject("dnc", Kernel::robust);
  CHECK(dnc.expect.kind == properties::Expectation::dt);
  REQUIRE(dnc.reference);
  CHECK(dnc.reference->name == "cgal");
  CHECK(make_subject("cgal", Kernel::robust).reference->name == "bowyer-watson");
  CHECK(make_subject("cgal-mesh", Kernel::robust).expect.kind == properties::Expectation::quality);
  CHECK(make_subject("cgal-mesh", Kernel::robust).reference == nullptr);
  CHECK(make_subject("flip", Kernel::naive).options.kernel == Kernel::naive);
  CHECK_THROWS_WITH(make_subject("nonesuch", Kernel::robust),
                    Catch::Contains("no implementation named 'nonesuch'"));
}

TEST_CASE("campaign: evaluate tells each kind of failure apart", "[campaign]") {
  Input square;
  square.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.25}};
  Limits limits;
  limits.seconds = 2;

  CHECK(evaluate(make_subject("dnc", Kernel::robust), square, limits).kind == Verdict::Kind::pass);

  Implementation dropper = broken("drops-a-triangle", [](const Input&, Mesh& m) { m.triangles.pop_back(); });
  Verdict dropped = evaluate(make_subject(dropper, Kernel::robust), square, limits, true);
  CHECK(dropped.kind == Verdict::Kind::violation);
  CHECK_FALSE(dropped.property.empty());
  CHECK_FALSE(dropped.violations.empty());
  REQUIRE(dropped.has_mesh);
  CHECK(dropped.mesh.vertices == square.points);

  Implementation crasher = broken("crashes", [](const Input&, Mesh&) { std::raise(SIGSEGV); });
  Verdict crashed = evaluate(make_subject(crasher, Kernel::robust), square, limits);
  CHECK(crashed.kind == Verdict::Kind::crashed);
  CHECK_THAT(crashed.detail, Catch::Contains("signal 11"));

  Implementation thrower = broken("throws", [](const Input&, Mesh&) { throw std::runtime_error("walk: budget"); });
  Verdict threw = evaluate(make_subject(thrower, Kernel::robust), square, limits);
  CHECK(threw.kind == Verdict::Kind::threw);
  CHECK(threw.detail == "threw: walk: budget");

  Implementation hanger = broken("hangs", [](const Input&, Mesh&) { for (;;) ::pause(); });
  Limits quick;
  quick.seconds = 0.3;
  CHECK(evaluate(make_subject(hanger, Kernel::robust), square, quick).kind == Verdict::Kind::timed_out);

  // A flipped diagonal keeps the mesh valid: only the Delaunay property (and the cross-check)
  // can see it. On the square with a fifth point the flip of one interior edge is illegal.
  Implementation flipper = broken("flips-an-edge", [](const Input& in, Mesh& m) {
    for (std::size_t a = 0; a < m.triangles.size(); ++a)
      for (std::size_t b = a + 1; b < m.triangles.size(); ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            Triangle& s = m.triangles[a];
            Triangle& t = m.triangles[b];
            uint32_t p = s[i], q = s[(i + 1) % 3];
            if (t[j] != q || t[(j + 1) % 3] != p) continue;
            uint32_t r = s[(i + 2) % 3], u = t[(j + 2) % 3];
            if (oracle::orient2d(in.points[r], in.points[u], in.points[q]) <= 0 ||
                oracle::orient2d(in.points[u], in.points[r], in.points[p]) <= 0)
              continue;  // not convex: the flip would not be a valid mesh
            s = {r, u, q};
            t = {u, r, p};
            return;
          }
  });
  Verdict flipped = evaluate(make_subject(flipper, Kernel::robust), square, limits);
  CHECK(flipped.kind == Verdict::Kind::violation);
  CHECK(flipped.property == "delaunay");
}

TEST_CASE("campaign: our implementations run clean on a small campaign", "[campaign]") {
  CampaignOptions o;
  o.impls = {"dnc", "bowyer-watson"};
  o.families = {"uniform", "grid", "lattice-circle", "kettner"};
  o.sizes = {3, 16, 200};
  o.seconds = 120;
  o.jobs = 2;
  o.corpus = {fs::path(CIRCUMSPECT_SOURCE_DIR) / "corpus"};
  CampaignResult r = run_campaign(o);
  INFO(matrix_text(r));
  CHECK(r.clean());
  CHECK(r.exit_status() == 0);
  CHECK(r.cases_not_run == 0);
  CHECK(r.rows.front() == "corpus");
  const Cell& grid = r.cell("dnc", "grid");
  CHECK(grid.passed == 4 + 4 + 2);  // seeds per size: 4 up to 64 points, then 2
  CHECK(grid.failed == 0);
  CHECK(r.cell("bowyer-watson", "corpus").passed > 10);
  CHECK(r.findings.empty());
  auto json = campaign_json(r);
  CHECK_THAT(json, Catch::Contains("\"clean\": true"));
  CHECK_THAT(campaign_junit(r), Catch::Contains("<testsuite name=\"dnc\""));
  CHECK_THAT(campaign_junit(r), !Catch::Contains("<failure"));
}

TEST_CASE("campaign: a broken subject is found, shrunk, saved, pictured", "[campaign]") {
  // Crashes whenever the origin is one of the points: shrinking must keep that point only
  // (2 or 3 points remain at most, as a mesh needs none to crash).
  Implementation origin_crash = broken("origin-crash", [](const Input& in, Mesh&) {
    if (has_point_at_origin(in)) std::raise(SIGSEGV);
  });
  // Drops the last triangle of any mesh with at least 6: a `valid`/`euler` violation.
  Implementation dropper = broken("drops-a-triangle", [](const Input&, Mesh& m) {
    if (m.triangles.size() >= 6) m.triangles.pop_back();
  });
  fs::path save = scratch("save");
  fs::path report = scratch("report");
  CampaignOptions o;
  o.extra = {origin_crash, dropper};
  o.families = {"grid"};  // the grid family's first point is the origin
  o.sizes = {16, 64};
  o.seconds = 120;
  o.jobs = 2;
  o.save_dir = save;
  CampaignResult r = run_campaign(o);
  INFO(matrix_text(r));
  CHECK_FALSE(r.clean());
  CHECK(r.exit_status() == 3);  // a crash outranks a violation
  REQUIRE(r.findings.size() == 2);
  for (const Finding& f : r.findings) {
    INFO(f.failure.impl << ": " << f.verdict.detail);
    CHECK(f.input.points.size() <= 8);
    CHECK(f.input.points.size() < f.failure.points);
    REQUIRE(fs::exists(f.saved));
    // The saved file is readable and fails in the same way again.
    Input again = read_input(f.saved);
    CHECK(again.points == f.input.points);
    const Implementation& impl = f.failure.impl == "origin-crash" ? origin_crash : dropper;
    Verdict v = evaluate(make_subject(impl, Kernel::robust), again, o.limits);
    CHECK(v.same_failure(f.verdict));
    CHECK_THAT(f.snippet, Catch::Contains("TEST_CASE"));
  }
  const Finding& crash = r.findings[0].failure.impl == "origin-crash" ? r.findings[0] : r.findings[1];
  CHECK(crash.verdict.kind == Verdict::Kind::crashed);
  CHECK(crash.input.points.size() == 1);
  CHECK(has_point_at_origin(crash.input));

  // Saving the same finding again names the same file and does not overwrite it.
  fs::path first = r.findings[0].saved;
  auto before = fs::last_write_time(first);
  CHECK(save_atomically(save, first.filename().string(), "different text") == first);
  CHECK(fs::last_write_time(first) == before);
  CHECK(read_file_text(first) != "different text");

  write_html_report(r, report);
  CHECK(fs::exists(report / "index.html"));
  CHECK(fs::exists(report / "finding-1.svg"));
  std::string junit = campaign_junit(r);
  CHECK_THAT(junit, Catch::Contains("<failure"));
  CHECK_THAT(matrix_text(r), Catch::Contains("FINDING 1"));
  fs::remove_all(save);
  fs::remove_all(report);
}

TEST_CASE("campaign: a time budget leaves cases not run, counted", "[campaign]") {
  CampaignOptions o;
  o.impls = {"flip"};
  o.families = {"uniform"};
  o.sizes = {100000, 100000, 100000, 100000, 100000, 100000, 100000, 100000};
  o.seconds = 0.5;
  o.jobs = 1;
  CampaignResult r = run_campaign(o);
  CHECK(r.cases_not_run > 0);
  CHECK(r.cases_run + r.cases_not_run == 8);
  CHECK(r.cell("flip", "uniform").not_run == r.cases_not_run);
}

TEST_CASE("campaign: corpus files are read as the targets read them", "[campaign]") {
  fs::path dir = scratch("corpus");
  fs::create_directories(dir / "fuzz_io");
  fs::create_directories(dir / "fuzz_dnc");
  std::ofstream(dir / "fuzz_io" / "junk") << "not points";
  std::ofstream(dir / "fuzz_dnc" / "square.node") << "# a square\n4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  // A mesh (a .node beside its .ele) is not an input.
  std::ofstream(dir / "mesh.node") << "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  std::ofstream(dir / "mesh.ele") << "1 3 0\n1 1 2 3\n";
  std::vector<Point> unit_points = {{-0.0, 5e-324}, {1e300, -1}, {0.1, 0.2}};
  std::vector<uint8_t> unit = encode_points(unit_points);
  std::ofstream(dir / "fuzz_dnc" / "unit", std::ios::binary)
      .write(reinterpret_cast<const char*>(unit.data()), static_cast<std::streamsize>(unit.size()));
  std::vector<std::string> warnings;
  auto inputs = corpus_inputs({dir}, [&](const std::string& w) { warnings.push_back(w); });
  REQUIRE(inputs.size() == 2);
  CHECK(inputs[0].second.points.size() == 4);
  const std::vector<Point>& decoded = inputs[1].second.points;
  REQUIRE(decoded.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(std::bit_cast<uint64_t>(decoded[i].x) == std::bit_cast<uint64_t>(unit_points[i].x));
    CHECK(std::bit_cast<uint64_t>(decoded[i].y) == std::bit_cast<uint64_t>(unit_points[i].y));
  }
  CHECK(warnings.empty());

  // The readable form of a unit decodes to the same points, bit for bit.
  std::string text = readable_unit(unit, "test unit");
  CHECK(text.rfind("# test unit", 0) == 0);
  std::vector<Point> back =
      decode_points(reinterpret_cast<const uint8_t*>(text.data()), text.size(), 64);
  REQUIRE(back.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(std::bit_cast<uint64_t>(back[i].x) == std::bit_cast<uint64_t>(unit_points[i].x));
    CHECK(std::bit_cast<uint64_t>(back[i].y) == std::bit_cast<uint64_t>(unit_points[i].y));
  }
  fs::remove_all(dir);
}

TEST_CASE("campaign: a constrained target's unit reads back from its .poly text", "[campaign]") {
  std::mt19937_64 rng(5);
  int with_segments = 0;
  for (int k = 0; k < 200; ++k) {
    std::vector<uint8_t> unit(16 + rng() % 300);
    for (auto& b : unit) b = static_cast<uint8_t>(rng());
    const Input in = decode_pslg(unit.data(), unit.size(), kCdtTargetMaxPoints,
                                 kCdtTargetMaxSegments);
    const std::string text = readable_pslg_unit(unit, "unit " + std::to_string(k));
    const Input back = decode_pslg(reinterpret_cast<const uint8_t*>(text.data()), text.size(),
                                   kCdtTargetMaxPoints, kCdtTargetMaxSegments);
    INFO(text);
    REQUIRE(back.points.size() == in.points.size());
    for (std::size_t i = 0; i < in.points.size(); ++i) {
      CHECK(std::bit_cast<uint64_t>(back.points[i].x) == std::bit_cast<uint64_t>(in.points[i].x));
      CHECK(std::bit_cast<uint64_t>(back.points[i].y) == std::bit_cast<uint64_t>(in.points[i].y));
    }
    CHECK(back.segments == in.segments);
    REQUIRE(back.holes.size() == in.holes.size());
    for (std::size_t i = 0; i < in.holes.size(); ++i)
      CHECK(std::bit_cast<uint64_t>(back.holes[i].x) == std::bit_cast<uint64_t>(in.holes[i].x));
    if (!in.segments.empty()) ++with_segments;
  }
  CHECK(with_segments > 50);
}

TEST_CASE("campaign: the shrunk Qhull findings in corpus/findings still fail", "[campaign]") {
  // Found by `circumspect run --impl qhull`: 4 rounded points near a circle that Qhull
  // triangulates with a non-Delaunay edge, and 3 points a few ulps from collinear on which it
  // throws a precision error. If Qhull ever gets them right this test says so.
  fs::path dir = fs::path(CIRCUMSPECT_SOURCE_DIR) / "corpus" / "findings";
  Subject qhull = make_subject("qhull", Kernel::robust);
  Limits limits;
  limits.seconds = 10;
  Verdict circle = evaluate(qhull, read_input(dir / "qhull-rounded-circle-58926793.node"), limits);
  CHECK(circle.kind == Verdict::Kind::violation);
  CHECK(circle.property == "delaunay");
  Verdict flat = evaluate(qhull, read_input(dir / "qhull-kettner-2438767.node"), limits);
  CHECK(flat.kind == Verdict::Kind::threw);
  CHECK_THAT(flat.detail, Catch::Contains("QH6154"));
  // Ours get them right.
  for (const char* name : {"qhull-rounded-circle-58926793.node", "qhull-kettner-2438767.node",
                           "qhull-clusters-2956230.node"})
    CHECK(evaluate(make_subject("dnc", Kernel::robust), read_input(dir / name), limits).kind ==
          Verdict::Kind::pass);
}

TEST_CASE("campaign: a finding that stays large is looked for elsewhere, smaller", "[campaign]") {
  // Throws on at least 12 points that include (7, 7), which the 64-point grid has: shrinking
  // that case stops at 12 points, none of which can go. It also throws on at most 6 points
  // with one left of the y axis, which small lattice circles have and the grid never does: the
  // campaign must find such an instance among the families and shrink that instead.
  Implementation picky{"picky", ImplKind::dt, "deliberately broken",
                       [](const Input& in, const Options&) -> Mesh {
                         bool seven = std::any_of(in.points.begin(), in.points.end(),
                                                  [](const Point& p) { return p == Point{7, 7}; });
                         bool left = std::any_of(in.points.begin(), in.points.end(),
                                                 [](const Point& p) { return p.x < 0; });
                         if ((in.points.size() >= 12 && seven) || (in.points.size() <= 6 && left))
                           throw std::runtime_error("picky");
                         return find_implementation("cgal")->triangulate(in, {});
                       }};
  CampaignOptions o;
  o.extra = {picky};
  o.families = {"grid", "lattice-circle"};
  o.sizes = {64};
  o.seconds = 120;
  o.jobs = 2;
  CampaignResult r = run_campaign(o);
  INFO(matrix_text(r));
  REQUIRE(r.findings.size() == 1);
  const Finding& f = r.findings[0];
  CHECK(f.failure.origin.family == "grid");
  CHECK(f.verdict.kind == Verdict::Kind::threw);
  CHECK_THAT(f.hunted, Catch::Contains("lattice-circle"));
  REQUIRE(f.input.points.size() <= 6);
  CHECK(std::any_of(f.input.points.begin(), f.input.points.end(),
                    [](const Point& p) { return p.x < 0; }));
  CHECK_THAT(campaign_json(r), Catch::Contains("\"hunted\": \"lattice-circle"));
  CHECK_THAT(matrix_text(r), Catch::Contains("FINDING 1: picky: threw — picky"));
  CHECK_THAT(matrix_text(r), Catch::Contains("(a smaller instance: lattice-circle"));
}

TEST_CASE("campaign: PSLG families run for subjects that read segments only", "[campaign]") {
  for (const Family& f : families()) {
    INFO(f.name);
    CHECK(family_applies(f, "dt") == !f.pslg);
    CHECK(family_applies(f, "cdt"));
    CHECK(family_applies(f, "quality"));
  }
  // With no time at all every case is counted as not run, by the subjects that would run it:
  // the whole default ladder for a point family, up to 10^4 points for a PSLG family.
  CampaignOptions o;
  o.impls = {"dnc", "cgal-cdt"};
  o.families = {"grid", "pslg-crack"};
  o.seconds = 0;
  o.jobs = 1;
  CampaignResult none = run_campaign(o);
  CHECK(none.cases_run == 0);
  const std::size_t point_ladder = 10 * 4 + 3 * 2 + 2, pslg_ladder = 10 * 4 + 3 * 2 + 1;
  CHECK(none.cell("dnc", "grid").not_run == point_ladder);
  CHECK(none.cell("cgal-cdt", "grid").not_run == point_ladder);
  CHECK(none.cell("cgal-cdt", "pslg-crack").not_run == pslg_ladder);
  CHECK(none.cell("dnc", "pslg-crack").not_run == 0);
  CHECK(none.cases_not_run == 2 * point_ladder + pslg_ladder);

  // Run: the dt subject's PSLG cell stays empty, the cdt subject's has every seed.
  o.sizes = {8};
  o.seconds = 60;
  o.jobs = 2;
  CampaignResult r = run_campaign(o);
  INFO(matrix_text(r));
  const Cell& skipped = r.cell("dnc", "pslg-crack");
  CHECK(skipped.passed + skipped.failed + skipped.not_run == 0);
  const Cell& ran = r.cell("cgal-cdt", "pslg-crack");
  CHECK(ran.passed + ran.failed == 4);
  CHECK(r.cell("dnc", "grid").passed == 4);
  CHECK(r.cases_run == 4 + 4 + 4);

  // Only dt subjects: the PSLG family is no row at all, and the run says why.
  o.impls = {"dnc"};
  CampaignResult dt_only = run_campaign(o);
  CHECK(std::find(dt_only.rows.begin(), dt_only.rows.end(), "pslg-crack") == dt_only.rows.end());
  CHECK(std::any_of(dt_only.warnings.begin(), dt_only.warnings.end(), [](const std::string& w) {
    return w.find("pslg-crack not run") != std::string::npos;
  }));
}

TEST_CASE("campaign: the constrained targets' units are read as PSLGs", "[campaign]") {
  fs::path dir = scratch("pslg-corpus");
  fs::create_directories(dir / "fuzz_cdt");
  fs::create_directories(dir / "fuzz_dnc");
  Input pslg{{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {-0.0, 0x1p-1074}},
             {{0, 1}, {1, 2}, {2, 3}, {3, 0}},
             {{2, 2}}};
  std::vector<uint8_t> unit = encode_pslg(pslg);
  for (const char* target : {"fuzz_cdt", "fuzz_dnc"})
    std::ofstream(dir / target / "unit", std::ios::binary)
        .write(reinterpret_cast<const char*>(unit.data()), static_cast<std::streamsize>(unit.size()));
  auto inputs = corpus_inputs({dir}, {});
  REQUIRE(inputs.size() == 2);
  const Input& as_pslg = inputs[0].second;  // corpus/fuzz_cdt sorts first
  REQUIRE(as_pslg.points.size() == 5);
  CHECK(std::bit_cast<uint64_t>(as_pslg.points[4].x) == std::bit_cast<uint64_t>(-0.0));
  CHECK(as_pslg.points[4].y == 0x1p-1074);
  CHECK(as_pslg.segments == pslg.segments);
  CHECK(as_pslg.holes == pslg.holes);
  // The same bytes in a point target's directory are a point set (and not the same one).
  CHECK(inputs[1].second.segments.empty());
  fs::remove_all(dir);
}
