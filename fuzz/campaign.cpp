#include "fuzz/campaign.h"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/io.h"
#include "fuzz/decode.h"
#include "fuzz/generators.h"
#include "fuzz/shrink.h"
#include "registry/exec.h"

namespace circumspect::fuzz {

namespace {

using Json = nlohmann::json;

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string describe_violation(const properties::Violation& v) {
  return v.property + ": " + v.reason;
}

// Doubles cross the pipe as their bit patterns: the child's mesh must come back exactly.
Json points_json(const std::vector<Point>& points) {
  Json out = Json::array();
  for (const Point& p : points)
    out.push_back({std::bit_cast<uint64_t>(p.x), std::bit_cast<uint64_t>(p.y)});
  return out;
}

std::vector<Point> points_from(const Json& j) {
  std::vector<Point> out;
  for (const auto& p : j)
    out.push_back({std::bit_cast<double>(p[0].get<uint64_t>()),
                   std::bit_cast<double>(p[1].get<uint64_t>())});
  return out;
}

constexpr std::size_t kViolationsKept = 8;

// A detail is one line (the matrix, file headers and JUnit messages show it): Qhull's and CGAL's
// messages span dozens of lines, so whitespace runs become one space and the text is cut.
std::string one_line(const std::string& text, std::size_t limit = 300) {
  std::string out;
  for (char c : text) {
    bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (space) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (out.size() > limit) out = out.substr(0, limit) + " …";
  return out;
}

std::string_view exec_verdict_kind(ExecFailure::Kind kind) {
  switch (kind) {
    case ExecFailure::Kind::crashed:
    case ExecFailure::Kind::nonzero_exit: return "crashed";  // as the sandbox names its own
    case ExecFailure::Kind::timed_out: return "timed-out";
    case ExecFailure::Kind::out_of_memory: return "out-of-memory";
    case ExecFailure::Kind::unreadable_output: return "threw";
  }
  return "threw";
}

// The child's side of evaluate(): everything that can crash runs here.
std::string evaluate_here(const Subject& subject, const Input& input, bool keep_mesh) {
  Mesh mesh;
  try {
    mesh = subject.impl->triangulate(input, subject.options);
  } catch (const ExecFailure& e) {
    // An external program's end, judged in its own process: the verdict this child would have
    // given had the program's work been done here. Output that does not read is the program
    // failing to produce a mesh, as an implementation that throws.
    return Json{{"kind", exec_verdict_kind(e.kind())}, {"detail", e.what()}}.dump();
  }
  Json out = {{"kind", "pass"}};
  properties::Report report = properties::check(input, mesh, subject.expect);
  std::vector<properties::Violation> found = report.violations;
  // A mesh with no triangles that passes the checks is certified as the only right answer
  // (fewer than three distinct points, or all collinear), so there is nothing to compare; and
  // CGAL, the usual reference, takes quadratic time on collinear input (17.6 s at 10^5 points).
  // Crossing segments are split where each implementation rounds (or snaps) their crossing, a
  // policy of its own (properties::crossing_rounded): such meshes are certified, not compared.
  const bool pslg = subject.expect.kind != properties::Expectation::dt;
  if (found.empty() && subject.reference && !mesh.triangles.empty() &&
      !(pslg && (properties::crossing_rounded(input) || properties::seed_on_constraint(input)))) {
    Options reference_options;
    reference_options.min_angle_deg = subject.options.min_angle_deg;
    reference_options.max_area = subject.options.max_area;
    reference_options.keep_convex_hull = subject.options.keep_convex_hull;
    // The reference's own failure is not the subject's: the subject's mesh is certified by the
    // exact checks already, so the comparison is skipped and the run says why.
    try {
      Mesh reference = subject.reference->triangulate(input, reference_options);
      // Other Steiner points (CGAL constructs crossings inexactly, even representable ones):
      // a rounding policy's difference, certified by the checks but not compared.
      // Nor when a crossing was snapped to a vertex a few ulps away, by either (cdt.h).
      if (!pslg || (reference.vertices.size() == mesh.vertices.size() &&
                    properties::crossings_are_vertices(input, mesh) &&
                    properties::crossings_are_vertices(input, reference)))
        found = properties::same_subdivision(input, mesh, reference);
      if (!found.empty()) {
        // Both cannot be right: a Delaunay subdivision is unique. Say which the checkers blame.
        properties::Report theirs = properties::check(input, reference, subject.expect);
        found.front().reason +=
            " (compared with " + subject.reference->name + ", whose mesh " +
            (theirs.ok() ? std::string("passes the checks too")
                         : "fails " + describe_violation(theirs.violations[0])) +
            ")";
      }
    } catch (const std::exception& e) {
      out["note"] = "not compared: the reference " + subject.reference->name + " threw: " + e.what();
    }
  }
  if (!found.empty()) {
    out["kind"] = "violation";
    out["property"] = found.front().property;
    out["detail"] = describe_violation(found.front());
    Json list = Json::array();
    for (std::size_t i = 0; i < found.size() && i < kViolationsKept; ++i)
      list.push_back({{"property", found[i].property},
                      {"triangles", found[i].triangles},
                      {"vertices", found[i].vertices},
                      {"reason", found[i].reason}});
    out["violations"] = list;
  }
  if (keep_mesh) {
    out["vertices"] = points_json(mesh.vertices);
    out["triangles"] = mesh.triangles;
    out["segments"] = mesh.segments;
  }
  return out.dump();
}

Verdict verdict_from_json(const Json& j) {
  Verdict v;
  if (j["kind"] == "violation") {
    v.kind = Verdict::Kind::violation;
    v.property = j["property"];
    v.detail = j["detail"];
    for (const auto& e : j["violations"])
      v.violations.push_back({e["property"], e["triangles"].get<std::vector<uint32_t>>(),
                              e["vertices"].get<std::vector<uint32_t>>(), e["reason"]});
  } else if (j["kind"] == "threw") {
    v.kind = Verdict::Kind::threw;
    v.detail = one_line(j["detail"]);
  } else if (j["kind"] == "out-of-memory") {
    v.kind = Verdict::Kind::out_of_memory;
    v.detail = j["detail"];
  } else if (j["kind"] == "crashed" || j["kind"] == "timed-out") {  // an external program's
    v.kind = j["kind"] == "crashed" ? Verdict::Kind::crashed : Verdict::Kind::timed_out;
    v.detail = one_line(j["detail"]);
  }
  if (j.contains("vertices")) {
    v.has_mesh = true;
    v.mesh.vertices = points_from(j["vertices"]);
    v.mesh.triangles = j["triangles"].get<std::vector<Triangle>>();
    v.mesh.segments = j["segments"].get<std::vector<Segment>>();
  }
  if (j.contains("seconds")) v.seconds = j["seconds"];
  if (j.contains("note")) v.note = j["note"];
  return v;
}

Verdict verdict_from(const ChildResult& child) {
  Verdict v;
  v.seconds = child.seconds;
  switch (child.status) {
    case ChildResult::Status::completed: break;
    case ChildResult::Status::threw: v.kind = Verdict::Kind::threw; break;
    case ChildResult::Status::crashed: v.kind = Verdict::Kind::crashed; break;
    case ChildResult::Status::timed_out: v.kind = Verdict::Kind::timed_out; break;
    case ChildResult::Status::out_of_memory: v.kind = Verdict::Kind::out_of_memory; break;
  }
  if (child.status != ChildResult::Status::completed) {
    v.detail = one_line(child.describe());
    return v;
  }
  Verdict parsed = verdict_from_json(Json::parse(child.payload));
  parsed.seconds = child.seconds;
  return parsed;
}

// Many small cases in one child: a fork costs milliseconds here (5.5 ms for an empty C
// program), more than triangulating and checking a few dozen points. Each case's exceptions are
// caught in the child, so only a crash, a hang or the memory limit ends the batch, and then
// every case of it is run again in a child of its own (run_campaign), which puts the blame on
// the right one.
std::string evaluate_batch_here(const Subject& subject, const std::vector<const Input*>& inputs) {
  std::string out = "[";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    auto t0 = std::chrono::steady_clock::now();
    Json one;
    try {
      one = Json::parse(evaluate_here(subject, *inputs[i], false));
    } catch (const std::bad_alloc&) {
      // The memory limit holds for the whole batch, so earlier cases' memory may be to blame:
      // end the batch, and the campaign runs each of its cases alone.
      throw;
    } catch (const std::exception& e) {
      one = {{"kind", "threw"}, {"detail", std::string("threw: ") + e.what()}};
    }
    one["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (i > 0) out += ',';
    out += one.dump();
  }
  return out + "]";
}

const Implementation& implementation(const std::string& name) {
  const Implementation* impl = find_implementation(name);
  if (!impl)
    throw std::invalid_argument("no implementation named '" + name +
                                "' (see `circumspect impls`)");
  return *impl;
}

// Sizes 3 … 10^5: small sizes, where degeneracies are dense and failures shrink fast, get more
// seeds.
const std::vector<std::size_t> kDefaultSizes = {3,  4,  5,   6,   8,    12,    16,    24,
                                                32, 64, 128, 256, 1000, 10000, 100000};

unsigned seeds_for(std::size_t n) { return n <= 64 ? 4 : n <= 1000 ? 2 : 1; }


std::string file_safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '-';
  return s;
}


// A case to run: its origin and, once generated, its input.
struct Case {
  CaseOrigin origin;
  Input input;
  bool generated = false;
  std::size_t pending = 0;  // subjects not yet reported
  bool pslg = false;        // from a PSLG family: run only by subjects that read segments
};

// PSLG families at most this large in the default ladder: a constrained triangulation and its
// check cost several times a point set's, and the benchmark, not the campaign, covers 10^5.
constexpr std::size_t kDefaultPslgSizeLimit = 10000;

// The PSLG units of the constrained fuzz targets (fuzz_cdt, fuzz_cdt_differential) live in
// directories named after them; they decode as those targets decode them.
bool holds_pslg_units(const std::filesystem::path& file) {
  return file.parent_path().filename().string().rfind("fuzz_cdt", 0) == 0;
}

}  // namespace

std::string input_file_text(const std::vector<std::string>& header, const Input& input) {
  std::string out;
  for (const std::string& line : header) {
    out += "# ";
    for (char c : line) out += (c == '\n' || c == '\r') ? ' ' : c;
    out += '\n';
  }
  return out + (input_file_extension(input) == ".poly" ? poly_text(input) : node_text(input.points));
}

bool family_applies(const Family& family, std::string_view expect) {
  return !family.pslg || expect != "dt";
}

std::string_view input_file_extension(const Input& input) {
  return input.segments.empty() && input.holes.empty() ? ".node" : ".poly";
}

uint64_t content_hash(std::string_view text) {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a, 64 bits
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string_view verdict_kind_name(Verdict::Kind kind) {
  switch (kind) {
    case Verdict::Kind::pass: return "pass";
    case Verdict::Kind::violation: return "violation";
    case Verdict::Kind::threw: return "threw";
    case Verdict::Kind::crashed: return "crashed";
    case Verdict::Kind::timed_out: return "timed-out";
    case Verdict::Kind::out_of_memory: return "out-of-memory";
  }
  return "?";
}

bool Verdict::same_failure(const Verdict& other) const {
  if (kind != other.kind) return false;
  if (kind == Kind::violation) return property == other.property;
  return true;
}

Subject make_subject(const std::string& name, Kernel kernel) {
  return make_subject(implementation(name), kernel);
}

Subject make_subject(const Implementation& impl, Kernel kernel) {
  const std::string& name = impl.name;
  Subject s;
  s.impl = &impl;
  s.options.kernel = kernel;
  s.expect.kind = properties::parse_expectation(s.impl->expect);
  // Findings are saved and drawn numbered from 1 (node_text, Triangle's default): the reasons
  // must name vertices as those files do.
  s.expect.index_base = 1;
  if (s.expect.kind == properties::Expectation::quality)
    s.expect.min_angle_deg = s.options.min_angle_deg;
  std::string reference;
  if (s.impl->expect == "dt") reference = name == "cgal" ? "bowyer-watson" : "cgal";
  if (s.impl->expect == "cdt" && name != "cgal-cdt") reference = "cgal-cdt";
  // A refiner's Steiner points are its own choice: there is no mesh to compare it with.
  if (!reference.empty()) s.reference = &implementation(reference);
  return s;
}

Verdict evaluate(const Subject& subject, const Input& input, const Limits& limits,
                 bool keep_mesh) {
  return verdict_from(
      run_in_child([&] { return evaluate_here(subject, input, keep_mesh); }, limits));
}

std::vector<std::pair<CaseOrigin, Input>> corpus_inputs(
    const std::vector<std::filesystem::path>& roots,
    const std::function<void(const std::string&)>& warn) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const fs::path& root : roots) {
    if (fs::is_regular_file(root)) {
      files.push_back(root);
      continue;
    }
    if (!fs::is_directory(root)) {
      if (warn) warn(root.string() + ": no such file or directory");
      continue;
    }
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
         ++it) {
      const fs::path& p = it->path();
      // Reader inputs (mostly not point sets at all) and hidden files are not cases.
      if (it->is_directory() && (p.filename() == "fuzz_io" || p.filename().string()[0] == '.')) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file() && p.filename().string()[0] != '.') files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<std::pair<CaseOrigin, Input>> out;
  for (const fs::path& p : files) {
    std::string ext = p.extension().string();
    CaseOrigin origin{"corpus", p.string(), "", 0, 0};
    try {
      if (ext == ".ele") continue;
      if (ext == ".node" && fs::exists(fs::path(p).replace_extension(".ele"))) continue;
      if (ext == ".node" || ext == ".poly" || ext == ".off" || ext == ".json") {
        out.emplace_back(origin, read_input(p));
      } else if (ext.empty() || ext == ".bin") {
        std::string bytes = read_file_text(p);
        const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
        Input input;
        if (holds_pslg_units(p))
          input = decode_pslg(data, bytes.size(), kCdtTargetMaxPoints, kCdtTargetMaxSegments);
        else
          input.points = decode_points(data, bytes.size(), 64);
        out.emplace_back(origin, std::move(input));
      }
    } catch (const InputError& e) {
      if (warn) warn(std::string(e.what()) + " (corpus file skipped)");
    }
  }
  for (auto& [origin, input] : out) origin.n = input.points.size();
  return out;
}

std::string readable_unit(const std::vector<uint8_t>& bytes, const std::string& origin,
                          std::size_t max_points) {
  std::vector<Point> points = decode_points(bytes.data(), bytes.size(), max_points);
  return "# " + origin + "\n# " + std::to_string(points.size()) +
         " points decoded from a fuzz unit of " + std::to_string(bytes.size()) +
         " bytes; every coordinate reads back to the same double\n" + node_text(points);
}

std::string readable_pslg_unit(const std::vector<uint8_t>& bytes, const std::string& origin,
                               std::size_t max_points, std::size_t max_segments) {
  Input input = decode_pslg(bytes.data(), bytes.size(), max_points, max_segments);
  return input_file_text({origin, std::to_string(input.points.size()) + " points, " +
                                      std::to_string(input.segments.size()) + " segments and " +
                                      std::to_string(input.holes.size()) +
                                      " holes decoded from a fuzz unit of " +
                                      std::to_string(bytes.size()) +
                                      " bytes; every coordinate reads back to the same double"},
                         Input{input.points, input.segments, input.holes});
}

std::filesystem::path save_atomically(const std::filesystem::path& dir, const std::string& name,
                                      const std::string& text) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  static unsigned counter = 0;
  fs::path tmp = dir / (".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::path final_path = dir / name;
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  // link() fails with EEXIST instead of replacing: an earlier finding is never overwritten.
  if (::link(tmp.c_str(), final_path.c_str()) != 0 && errno != EEXIST) {
    int err = errno;
    fs::remove(tmp);
    throw std::runtime_error(final_path.string() + ": " + std::strerror(err));
  }
  fs::remove(tmp);
  return final_path;
}

const Cell& CampaignResult::cell(const std::string& impl, const std::string& row) const {
  for (const Cell& c : cells)
    if (c.impl == impl && c.row == row) return c;
  throw std::out_of_range("no cell " + impl + " × " + row);
}

int CampaignResult::exit_status() const {
  bool violation = false, broke = false;
  for (const Failure& f : failures)
    (f.verdict.kind == Verdict::Kind::violation ? violation : broke) = true;
  return broke ? 3 : violation ? 1 : 0;
}

CampaignResult run_campaign(const CampaignOptions& options) {
  const double start = now_seconds();
  const double deadline = start + options.seconds;
  if (options.shards == 0 || options.shard >= options.shards)
    throw std::invalid_argument("--shard I/N needs 1 ≤ I ≤ N");

  CampaignResult result;
  result.kernel = options.kernel;
  result.shard = options.shard;
  result.shards = options.shards;
  result.impls = options.impls;
  // By default ours, but not the refiner: Delaunay refinement of every point family (clusters,
  // subnormal spreads) is a run of its own (`--impl refine`), not part of the quick default.
  if (result.impls.empty() && options.extra.empty())
    for (const auto& impl : implementations())
      if (impl.kind != ImplKind::peer && impl.kind != ImplKind::refine)
        result.impls.push_back(impl.name);
  std::vector<Subject> subjects;
  for (const std::string& name : result.impls) subjects.push_back(make_subject(name, options.kernel));
  for (const Implementation& impl : options.extra) {
    subjects.push_back(make_subject(impl, options.kernel));
    result.impls.push_back(impl.name);
  }

  std::vector<std::string> family_names = options.families;
  if (family_names.empty())
    for (const auto& f : families()) family_names.emplace_back(f.name);
  for (const std::string& name : family_names)
    if (!find_family(name))
      throw std::invalid_argument("no family named '" + name + "' (see `circumspect gen --list`)");

  // PSLG families only when some subject reads segments (a dt subject would learn nothing new
  // from them: it ignores the segments).
  auto applies = [&](std::size_t subject, const std::string& family) {
    return family_applies(*find_family(family), subjects[subject].impl->expect);
  };
  std::erase_if(family_names, [&](const std::string& name) {
    for (std::size_t s = 0; s < subjects.size(); ++s)
      if (applies(s, name)) return false;
    if (!options.families.empty())
      result.warnings.push_back("family " + name + " not run: no subject reads segments");
    return true;
  });

  // The cases: corpus files first, then every family size by size, so that a time budget that
  // runs out has covered every family at the small sizes (where failures shrink fastest).
  std::vector<Case> cases;
  if (!options.corpus.empty()) {
    result.rows.push_back("corpus");
    for (auto& [origin, input] :
         corpus_inputs(options.corpus, [&](const std::string& w) { result.warnings.push_back(w); }))
      cases.push_back(Case{origin, std::move(input), true, 0});
  }
  for (const std::string& name : family_names) result.rows.push_back(name);
  const std::vector<std::size_t>& sizes = options.sizes.empty() ? kDefaultSizes : options.sizes;
  for (std::size_t n : sizes)
    for (const std::string& name : family_names) {
      bool pslg = find_family(name)->pslg;
      if (pslg && options.sizes.empty() && n > kDefaultPslgSizeLimit) continue;
      for (uint64_t seed = 1; seed <= seeds_for(n); ++seed)
        cases.push_back(Case{{name, name + " n=" + std::to_string(n) + " seed=" + std::to_string(seed),
                              name, n, seed},
                             {}, false, 0, pslg});
    }
  if (options.shards > 1) {
    std::vector<Case> mine;
    for (std::size_t i = options.shard; i < cases.size(); i += options.shards)
      mine.push_back(std::move(cases[i]));
    cases = std::move(mine);
  }

  for (const std::string& row : result.rows)
    for (const std::string& impl : result.impls) result.cells.push_back(Cell{impl, row});
  auto cell_of = [&](std::size_t subject, const std::string& row) -> Cell& {
    std::size_t r = std::find(result.rows.begin(), result.rows.end(), row) - result.rows.begin();
    return result.cells[r * subjects.size() + subject];
  };

  // Whether a subject runs a case: every subject runs the corpus and the point families.
  auto runs = [&](std::size_t subject, const Case& k) {
    return !k.pslg || applies(subject, k.origin.family);
  };
  // Cells of a row that a subject does not run stay empty ("-" in the matrix).

  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  result.jobs = jobs;
  ChildPool pool(jobs, options.limits);
  Progress progress;
  for (const Case& k : cases)
    for (std::size_t s = 0; s < subjects.size(); ++s) progress.total += runs(s, k);
  auto report = [&](std::string doing) {
    if (!options.progress) return;
    progress.elapsed = now_seconds() - start;
    progress.failures = result.failures.size();
    progress.findings = result.findings.size();
    progress.doing = std::move(doing);
    options.progress(progress);
  };

  // The first failure of each (implementation, kind, property) is shrunk; later ones only count,
  // unless its shrunk input is still above kSmall points: then up to kAttempts smaller failing
  // cases of the same kind are shrunk too, and the smallest result is the finding (a failure
  // can be 1-minimal at many points in one case and tiny in another).
  constexpr std::size_t kSmall = 8, kAttempts = 3, kBatch = 48;
  constexpr double kHuntSeconds = 10;
  struct Seen {
    std::size_t attempts = 0;
    std::size_t finding = SIZE_MAX;  // index into result.findings once shrunk
    std::size_t smallest_case = SIZE_MAX;  // points of the smallest case shrunk so far
  };
  using Key = std::tuple<std::size_t, Verdict::Kind, std::string>;
  std::map<Key, Seen> seen;
  struct ToShrink {
    std::size_t subject;
    std::size_t failure;  // index into result.failures
    Input input;
    Key key;
  };
  std::vector<ToShrink> to_shrink;

  // A submission is one subject on one case, or on a batch of small cases.
  struct Submission {
    std::size_t subject;
    std::vector<std::size_t> cases;
  };
  std::vector<Submission> submissions;
  auto submit = [&](std::size_t subject, std::vector<std::size_t> batch) {
    std::size_t tag = submissions.size();
    submissions.push_back(Submission{subject, batch});
    const Subject& sub = subjects[subject];
    if (batch.size() == 1) {
      const Input& input = cases[batch[0]].input;
      pool.submit(tag, [&sub, &input] { return evaluate_here(sub, input, false); });
    } else {
      std::vector<const Input*> inputs;
      for (std::size_t c : batch) inputs.push_back(&cases[c].input);
      pool.submit(tag, [&sub, inputs] { return evaluate_batch_here(sub, inputs); });
    }
  };

  constexpr std::size_t kNotesShown = 20;
  std::size_t notes = 0;
  auto record = [&](std::size_t c, std::size_t s, const Verdict& v) {
    Case& k = cases[c];
    Cell& cell = cell_of(s, k.origin.row);
    cell.seconds += v.seconds;
    ++result.cases_run;
    ++progress.done;
    if (v.failed()) {
      ++cell.failed;
      auto key = std::make_tuple(s, v.kind, v.property);
      result.failures.push_back(Failure{result.impls[s], k.origin, k.input.points.size(), v});
      Seen& known = seen[key];
      bool wanted = known.attempts == 0 ||
                    (known.attempts < kAttempts && known.finding != SIZE_MAX &&
                     result.findings[known.finding].input.points.size() > kSmall &&
                     k.input.points.size() < known.smallest_case);
      if (wanted) {
        ++known.attempts;
        known.smallest_case = std::min(known.smallest_case, k.input.points.size());
        to_shrink.push_back(ToShrink{s, result.failures.size() - 1, k.input, key});
      }
    } else {
      ++cell.passed;
    }
    if (!v.note.empty()) {
      if (++notes <= kNotesShown)
        result.warnings.push_back(result.impls[s] + " on " + k.origin.label + ": " + v.note);
      else if (notes == kNotesShown + 1)
        result.warnings.push_back("further notes like these are not shown");
    }
    if (--k.pending == 0) k.input = Input{};  // every subject has answered: free its points
    report(k.origin.label);
  };

  auto take = [&](std::size_t tag, const ChildResult& child) {
    const Submission sub = submissions[tag];  // a copy: submit() below may grow the vector
    if (sub.cases.size() == 1) return record(sub.cases[0], sub.subject, verdict_from(child));
    if (child.status != ChildResult::Status::completed) {
      // A crash, a hang or the memory limit ended the batch: every case again, alone.
      for (std::size_t c : sub.cases) submit(sub.subject, {c});
      return;
    }
    Json all = Json::parse(child.payload);
    for (std::size_t i = 0; i < sub.cases.size(); ++i)
      record(sub.cases[i], sub.subject, verdict_from_json(all.at(i)));
  };

  // Shrinks `input`, which failed as `failure` did; returns it unchanged (with a warning) when it
  // does not fail again alone.
  auto shrink_one = [&](const Subject& subject, const Input& input, const Verdict& failure,
                        const std::string& label, std::size_t& tests) -> Input {
    double left = deadline - now_seconds();
    if (left <= 0.5) return input;
    ShrinkOptions so;
    so.max_seconds = std::min(options.shrink_seconds, left);
    // No candidate may take longer than the time left.
    Limits limits = options.limits;
    if (limits.seconds <= 0 || limits.seconds > left) limits.seconds = left;
    std::string what = "shrinking " + subject.impl->name + " " +
                       std::string(verdict_kind_name(failure.kind)) +
                       (failure.property.empty() ? "" : " " + failure.property);
    so.progress = [&](const Input& now, std::size_t) {
      report(what + " (" + std::to_string(now.points.size()) + " points)");
    };
    try {
      ShrinkResult shrunk = shrink(
          input,
          [&](const Input& candidate) {
            return evaluate(subject, candidate, limits).same_failure(failure);
          },
          so);
      tests += shrunk.tests;
      return std::move(shrunk.input);
    } catch (const std::invalid_argument&) {
      // Run alone, the case did not fail the same way (a time-out near the limit on a busy
      // machine, say): it is kept as it was found, and the report says so.
      tests += 1;
      result.warnings.push_back(subject.impl->name + " on " + label + ": " +
                                std::string(verdict_kind_name(failure.kind)) +
                                " in the campaign, but not when run again alone");
      return input;
    }
  };

  // Searches the families at 4 … 24 points, with seeds the campaign does not use, for an input
  // that fails as `failure` did; at most `seconds`. Batches of small inputs go to children as in
  // the campaign; a batch that crashes is passed over (this is a search, not a verdict).
  auto hunt = [&](const Subject& subject, const Verdict& failure,
                  double seconds) -> std::optional<std::pair<std::string, Input>> {
    const double stop = now_seconds() + seconds;
    ChildPool hunters(jobs, options.limits);
    std::vector<std::vector<Input>> batches;
    std::vector<std::vector<std::string>> labels;
    std::vector<std::string> names_here;
    for (const std::string& name : family_names)
      if (family_applies(*find_family(name), subject.impl->expect)) names_here.push_back(name);
    if (names_here.empty()) return std::nullopt;
    std::size_t family = 0, n = 4;
    uint64_t seed = 1001;
    std::optional<std::pair<std::string, Input>> found;
    report("looking for a smaller instance for " + subject.impl->name);
    while (!found && now_seconds() < stop) {
      while (hunters.running() < jobs && now_seconds() < stop) {
        std::vector<Input> inputs;
        std::vector<std::string> names;
        for (std::size_t i = 0; i < kBatch; ++i) {
          const std::string& name = names_here[family];
          inputs.push_back(find_family(name)->generate(n, seed));
          names.push_back(name + " n=" + std::to_string(n) + " seed=" + std::to_string(seed));
          if (++family == names_here.size()) {
            family = 0;
            if (++n > 24) {
              n = 4;
              ++seed;
            }
          }
        }
        batches.push_back(std::move(inputs));
        labels.push_back(std::move(names));
        std::vector<const Input*> pointers;
        for (const Input& in : batches.back()) pointers.push_back(&in);
        hunters.submit(batches.size() - 1,
                       [&subject, pointers] { return evaluate_batch_here(subject, pointers); });
      }
      std::size_t tag = 0;
      ChildResult child;
      if (!hunters.next(tag, child)) break;
      if (child.status != ChildResult::Status::completed) continue;
      Json all = Json::parse(child.payload);
      for (std::size_t i = 0; i < all.size(); ++i)
        if (verdict_from_json(all[i]).same_failure(failure)) {
          found.emplace(labels[tag][i], batches[tag][i]);
          break;
        }
      batches[tag].clear();
    }
    return found;
  };

  auto shrink_found = [&] {
    for (ToShrink& job : to_shrink) {
      const Subject& subject = subjects[job.subject];
      const Failure& failure = result.failures[job.failure];
      Finding finding;
      finding.failure = failure;
      finding.input = job.input;
      finding.verdict = failure.verdict;
      if (options.shrink) {
        double t = now_seconds();
        finding.input = shrink_one(subject, job.input, failure.verdict, failure.origin.label,
                                   finding.shrink_tests);
        // Still large: the failure may be 1-minimal here and have small instances elsewhere
        // (dnc's walk budget, exhausted by 36 points of a corpus unit that none can lose, also
        // runs out on 7 points of a rounded circle). Look for one, and shrink that.
        double left = deadline - now_seconds();
        if (finding.input.points.size() > kSmall &&
            failure.verdict.kind != Verdict::Kind::timed_out && left > 4) {
          if (auto found = hunt(subject, failure.verdict, std::min(kHuntSeconds, left - 2))) {
            std::size_t tests = 0;
            Input small = shrink_one(subject, found->second, failure.verdict, found->first, tests);
            finding.shrink_tests += tests;
            if (small.points.size() < finding.input.points.size()) {
              finding.input = std::move(small);
              finding.hunted = found->first;
            }
          }
        }
        finding.shrink_seconds = now_seconds() - t;
      }
      // Once more in a fresh child, so that the finding's words (indices, counts) are the shrunk
      // input's, with the mesh of a violation for the picture (a small input's: it crosses the
      // pipe). A time-out is not run again: it would cost the whole limit.
      if (failure.verdict.kind != Verdict::Kind::timed_out &&
          finding.input.points.size() <= 20000 && deadline - now_seconds() > 0.5) {
        Verdict again = evaluate(subject, finding.input, options.limits,
                                 failure.verdict.kind == Verdict::Kind::violation);
        if (again.same_failure(failure.verdict)) {
          finding.verdict = std::move(again);
        } else if (finding.input.points.size() != job.input.points.size()) {
          result.warnings.push_back(subject.impl->name + ": the shrunk input of " +
                                    failure.origin.label +
                                    " did not fail again in a fresh process; kept unshrunk");
          finding.input = job.input;
        }
      }
      const Verdict& v = finding.verdict;
      finding.node_text = input_file_text(
          {"circumspect run: " + subject.impl->name + " (kernel " +
               std::string(kernel_name(options.kernel)) + ") " +
               std::string(verdict_kind_name(v.kind)) + (v.detail.empty() ? "" : ": " + v.detail),
           "from " + failure.origin.label + " (" + std::to_string(failure.points) +
               " points), shrunk to " + std::to_string(finding.input.points.size()) + " points" +
               (finding.hunted.empty() ? "" : " (a smaller instance, " + finding.hunted + ", shrunk)")},
          finding.input);
      finding.snippet = catch2_snippet(finding.input, subject.impl->name,
                                       properties::expectation_name(subject.expect.kind), v.detail,
                                       options.kernel);
      if (!options.save_dir.empty()) {
        // An external program's name is its whole command line: cut, to stay a file name.
        std::string name = file_safe(subject.impl->name.substr(0, 80)) +
                           (options.kernel == Kernel::robust ? "" : "-" + std::string(kernel_name(options.kernel))) +
                           "-" + file_safe(failure.origin.row) + "-" +
                           std::to_string(content_hash(finding.node_text) % 100000000) +
                           std::string(input_file_extension(finding.input));
        try {
          finding.saved = save_atomically(options.save_dir, name, finding.node_text);
        } catch (const std::exception& e) {
          result.warnings.push_back(std::string("could not save a finding: ") + e.what());
        }
      }
      Seen& known = seen[job.key];
      if (known.finding == SIZE_MAX) {
        known.finding = result.findings.size();
        result.findings.push_back(std::move(finding));
      } else if (finding.input.points.size() <
                 result.findings[known.finding].input.points.size()) {
        result.findings[known.finding] = std::move(finding);  // a smaller input of the same failure
      }
      report("");
    }
    to_shrink.clear();
  };

  // Cases of up to kBatchPoints points go to a child kBatchCases at a time; larger ones alone.
  constexpr std::size_t kBatchPoints = 256, kBatchCases = 48;
  std::size_t tag = 0;
  ChildResult child;
  std::vector<std::size_t> batch;
  auto flush = [&] {
    if (batch.empty()) return;
    for (std::size_t s = 0; s < subjects.size(); ++s) {
      std::vector<std::size_t> mine;
      for (std::size_t c : batch)
        if (runs(s, cases[c])) mine.push_back(c);
      if (mine.empty()) continue;
      if (subjects[s].impl->batch) {
        submit(s, std::move(mine));
        while (pool.next(tag, child, false)) take(tag, child);
      } else {
        for (std::size_t c : mine) {
          submit(s, {c});
          while (pool.next(tag, child, false)) take(tag, child);
        }
      }
    }
    batch.clear();
    if (!to_shrink.empty()) {
      // Shrinking runs its own children: let the pool's finish first, so that their time limits
      // measure their own work.
      while (pool.next(tag, child)) take(tag, child);
      shrink_found();
    }
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    Case& k = cases[c];
    std::size_t subjects_running = 0;
    for (std::size_t s = 0; s < subjects.size(); ++s) subjects_running += runs(s, k);
    auto not_run = [&] {
      for (std::size_t s = 0; s < subjects.size(); ++s) cell_of(s, k.origin.row).not_run += runs(s, k);
      result.cases_not_run += subjects_running;
    };
    if (subjects_running == 0) continue;
    if (now_seconds() > deadline) {
      not_run();
      continue;
    }
    // A large case is started only if it could run to its time limit and be shrunk before the
    // deadline: otherwise a hang found in the last seconds would be reported unshrunk.
    double reserve = (options.limits.seconds > 0 ? options.limits.seconds : 0) +
                     (options.shrink ? options.shrink_seconds : 0);
    std::size_t points = k.generated ? k.input.points.size() : k.origin.n;
    if (points > kBatchPoints && deadline - now_seconds() < reserve) {
      not_run();
      continue;
    }
    if (!k.generated) {
      k.input = find_family(k.origin.family)->generate(k.origin.n, k.origin.seed);
      k.generated = true;
    }
    k.pending = subjects_running;
    bool small = k.input.points.size() <= kBatchPoints;
    if (small) batch.push_back(c);
    if (!small || batch.size() == kBatchCases) flush();
    if (!small) {
      batch.push_back(c);
      flush();
    }
  }
  flush();
  while (pool.next(tag, child)) take(tag, child);
  shrink_found();
  result.seconds = now_seconds() - start;
  return result;
}

}  // namespace circumspect::fuzz
