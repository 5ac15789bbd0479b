// Benchmark: the refiner `refine` side by side with CGAL's Delaunay_mesher_2 (`cgal-mesh`), in
// one run on the same inputs. Two Markdown tables on stdout:
//
//  1. Economy, for each input × angle bound (no area bound): Steiner points (mesh vertices −
//     input points) and the ratio refine / cgal-mesh; the smallest angle outside the triangles
//     the checker excuses (rungs across input angles below 60°, properties/check.h) and the
//     smallest angle of all, both in double from the mesh; the exact `quality` check with the
//     bound (OK, or the number of violations; excused triangles are no violations); the CPU
//     time, best of R runs (default 3): the machine may be shared, and the code is
//     single-threaded, so CPU time is what stays comparable (the speed table gives wall too).
//  2. Speed: the square with a hole at 20° with an area bound chosen (by halving it from 2^-6)
//     so that refine makes about 10^6 triangles, both subjects with that bound (cgal-mesh maps
//     it to an edge bound, oracle/peers/peers.h): triangles, best time, ns per triangle, the
//     ratio, peak memory, and the same exact check.
//
// Every case is a fork()ed child (fuzz/sandbox.h) with a wall-time limit (60 s; 180 s for the
// 10^6-triangle speed cases; --limit, --speed-limit): CGAL's mesher is not promised to end above
// about 20.7° and may not end at 34°, and refine has the same limit. A case that runs out is "did not finish in 60 s". The child times only the
// triangulations (the first cold, the repeats on a warm heap; a run above a quarter of the limit
// is not repeated, and the table says so), then measures the first mesh and checks it
// (untimed), and reports back through the pipe.
//
//   bench_refine [--repeat R] [--limit SECONDS] [--speed-limit SECONDS] [--only economy|speed]
//   bench_refine --write-inputs DIR     writes square-hole.poly and spike-5deg.poly, then exits
//
// Inputs (built here; the first two are also bench/inputs/*.poly):
//   square-hole   [0,10]² with a hole: a square of side 2 centred at (3.7, 6.1), turned by 30°,
//                 its seed at the centre;
//   spike-5deg    [0,4]² with a spike on its right side, apex (4 + L, 2) over the base from
//                 (4, 1.65) to (4, 2.35), L = 0.35 / tan 2.5°: an input angle of 5°, all others
//                 90° or reflex;
//   star-10000    a star-shaped polygon of 10^4 vertices, vertex i at angle 2πi/n and radius
//                 1 + 0.3·w_i, w a random walk (std::mt19937_64 seeded 1, each step
//                 (u − 0.5)·2π/n with u = (bits >> 11)·2^-53, then the linear drift removed so
//                 that w_n = w_0 = 0): mild turns, no input angle below 60° (checked, printed).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/measure.h"
#include "core/io.h"
#include "fuzz/sandbox.h"
#include "impl/cdt/refine.h"
#include "properties/check.h"
#include "registry/registry.h"

namespace {

using namespace circumspect;
using Clock = std::chrono::steady_clock;
constexpr double kPi = std::numbers::pi;

// ---- inputs -------------------------------------------------------------------------------

// Appends a closed polygon's vertices and its edges as segments.
void add_ring(Input& input, const std::vector<Point>& ring) {
  const auto first = static_cast<uint32_t>(input.points.size());
  const auto n = static_cast<uint32_t>(ring.size());
  for (uint32_t i = 0; i < n; ++i) {
    input.points.push_back(ring[i]);
    input.segments.push_back({first + i, first + (i + 1) % n});
  }
}

Input square_with_hole() {
  Input input;
  add_ring(input, {{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  const Point centre{3.7, 6.1};
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  std::vector<Point> hole;
  for (auto [x, y] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
    hole.push_back({centre.x + c * x - s * y, centre.y + s * x + c * y});
  add_ring(input, hole);
  input.holes.push_back(centre);
  return input;
}

Input spike() {
  const double length = 0.35 / std::tan(2.5 * kPi / 180);
  Input input;
  add_ring(input, {{0, 0}, {4, 0}, {4, 1.65}, {4 + length, 2}, {4, 2.35}, {4, 4}, {0, 4}});
  return input;
}

Input star_polygon(std::size_t n, uint64_t seed) {
  std::mt19937_64 random(seed);
  const double step = 2 * kPi / static_cast<double>(n);
  std::vector<double> walk(n + 1, 0.0);
  for (std::size_t i = 1; i <= n; ++i) {
    const double u = static_cast<double>(random() >> 11) * 0x1p-53;  // uniform in [0, 1)
    walk[i] = walk[i - 1] + (u - 0.5) * step;
  }
  std::vector<Point> ring;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = walk[i] - walk[n] * static_cast<double>(i) / static_cast<double>(n);
    const double r = 1 + 0.3 * w, angle = step * static_cast<double>(i);
    ring.push_back({r * std::cos(angle), r * std::sin(angle)});
  }
  Input input;
  add_ring(input, ring);
  return input;
}

// The smallest angle (degrees, in [0, 180]) between two input segments at a common end, the
// angle Ruppert's termination argument and the checker's excuse are about.
double smallest_input_angle(const Input& input) {
  std::map<uint32_t, std::vector<uint32_t>> others;  // vertex -> the other ends of its segments
  for (const auto& [a, b] : input.segments) {
    others[a].push_back(b);
    others[b].push_back(a);
  }
  double smallest = 180;
  for (const auto& [v, ends] : others)
    for (std::size_t i = 0; i < ends.size(); ++i)
      for (std::size_t j = i + 1; j < ends.size(); ++j) {
        const Point &o = input.points[v], &p = input.points[ends[i]], &q = input.points[ends[j]];
        const double ux = p.x - o.x, uy = p.y - o.y, wx = q.x - o.x, wy = q.y - o.y;
        smallest = std::min(smallest, std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) *
                                          180 / kPi);
      }
  return smallest;
}

// ---- what a child reports -------------------------------------------------------------------

// A child's report: "key=value" lines; values never hold a newline.
using Fields = std::map<std::string, std::string>;

std::string encode(const Fields& fields) {
  std::string text;
  for (const auto& [key, value] : fields) text += key + "=" + value + "\n";
  return text;
}

Fields decode(const std::string& text) {
  Fields fields;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
    start = end + 1;
  }
  return fields;
}

double number(const Fields& fields, const std::string& key) {
  const auto it = fields.find(key);
  return it == fields.end() ? std::nan("") : std::strtod(it->second.c_str(), nullptr);
}

std::string count_text(uint64_t n) { return std::to_string(n); }

// The smallest of a triangle's three angles, degrees, in double.
double smallest_angle(const Point& a, const Point& b, const Point& c) {
  double smallest = 180;
  const Point* corner[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Point &o = *corner[k], &p = *corner[(k + 1) % 3], &q = *corner[(k + 2) % 3];
    const double ux = p.x - o.x, uy = p.y - o.y, wx = q.x - o.x, wy = q.y - o.y;
    smallest = std::min(smallest,
                        std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / kPi);
  }
  return smallest;
}

// How many violations a report stands for: each listed one, and for a capped property the
// count its summary ("... and N more") gives.
uint64_t summary_count(const properties::Violation& v) {
  constexpr std::string_view prefix = "... and ";
  if (!v.triangles.empty() || !v.vertices.empty() || !v.reason.starts_with(prefix)) return 0;
  return std::strtoull(v.reason.c_str() + prefix.size(), nullptr, 10);
}

// The check's excuse note ("min-angle: N triangles below the bound are excused …"): N, or 0.
uint64_t excused_in_notes(const properties::Report& report) {
  for (const std::string& note : report.notes)
    if (note.starts_with("min-angle: ") && note.find("excused") != std::string::npos)
      return std::strtoull(note.c_str() + 11, nullptr, 10);
  return 0;
}

// Measures a mesh (after its run was timed): sizes, the smallest angles, the exact check.
// The triangles below the bound that the check does not list as min-angle violations are the
// excused ones (the check counts them in a note, and the two counts are compared); when the
// min-angle list is capped at 100, the excused set is not known exactly and the smallest angle
// outside it is only an upper bound ("capped").
void analyse(const Input& input, const Mesh& mesh, const properties::Expect& expect,
             Fields& out) {
  out["vertices"] = count_text(mesh.vertices.size());
  out["triangles"] = count_text(mesh.triangles.size());
  out["steiner"] = count_text(mesh.vertices.size() - std::min(mesh.vertices.size(),
                                                              input.points.size()));
  const properties::Report report = properties::check(input, mesh, expect);
  std::set<uint32_t> flagged;
  bool capped = false;
  uint64_t violations = 0;
  std::set<std::string> properties_hit;
  for (const auto& v : report.violations) {
    properties_hit.insert(v.property);
    const uint64_t more = summary_count(v);
    violations += more ? more : 1;
    if (v.property != "min-angle") continue;
    if (more) capped = true;
    flagged.insert(v.triangles.begin(), v.triangles.end());
  }
  double all = 180, kept = 180;
  uint64_t excused = 0;
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& [i, j, k] = mesh.triangles[t];
    const double angle = smallest_angle(mesh.vertices[i], mesh.vertices[j], mesh.vertices[k]);
    all = std::min(all, angle);
    if (angle < expect.min_angle_deg && !flagged.contains(t))
      ++excused;
    else
      kept = std::min(kept, angle);
  }
  std::string hit;
  for (const auto& p : properties_hit) hit += (hit.empty() ? "" : ", ") + p;
  out["min_all"] = format_double(all);
  out["min_kept"] = format_double(kept);
  out["capped"] = capped ? "1" : "0";
  out["violations"] = count_text(violations);
  out["violated"] = hit;
  out["first_violation"] =
      report.violations.empty() ? "" : report.violations[0].property + ": " +
                                           report.violations[0].reason.substr(0, 160);
  out["excused_note"] = count_text(excused_in_notes(report));
  out["excused_derived"] = count_text(excused);
}

// ---- subjects and runs ------------------------------------------------------------------------

struct Subject {
  std::string name;
  // Triangulates; `stats` (may be null) receives refine's own account, when the subject has one.
  std::function<Mesh(const Input&, const Options&, impl::RefineStats*)> run;
};

// The runs of one case, in this (child) process, measured by bench/measure.h: the first, cold,
// then up to `repeat` − 1 more (the heap warm), best time kept, while the runs so far took below
// a quarter of the limit (so that the repeats and the analysis fit in it: a case that runs out
// did so in its first run). With an expectation, the mesh is then analysed. CPU time is the one
// reported: the code is single-threaded, so on an idle machine it is the wall time, and on a
// shared one it is the time that stays comparable.
std::string timed_runs(const Subject& subject, const Input& input, const Options& options,
                       const properties::Expect* expect, int repeat, double limit) {
  impl::RefineStats stats;
  bool first = true;  // the first run's account is the one kept (every run gives the same)
  Implementation runner{subject.name, ImplKind::refine, "", [&](const Input& in, const Options& o) {
                          impl::RefineStats* into = first ? &stats : nullptr;
                          first = false;
                          return subject.run(in, o, into);
                        }};
  bench::RunLimits limits;
  limits.repeat = repeat;
  limits.seconds = limit / 4;
  const bench::Measurement m = bench::time_runs(runner, input, options, limits);
  if (!m.failure.empty()) throw std::runtime_error(m.failure);  // the sandbox reports it
  const Mesh& mesh = m.mesh;
  Fields out;
  out["seconds"] = format_double(m.seconds);
  out["wall_seconds"] = format_double(m.wall_seconds);
  out["runs"] = std::to_string(m.runs);
  // The heap high-water of a run above the heap in use when it started (bench/heap.h).
  out["peak_kb"] =
      m.peak_bytes < 0 ? "nan" : count_text(static_cast<uint64_t>(m.peak_bytes) / 1024);
  out["triangles"] = count_text(mesh.triangles.size());
  if (expect) {
    analyse(input, mesh, *expect, out);
    out["corners"] = count_text(stats.corners);
    out["unplaceable"] = count_text(stats.unplaceable);
    out["flat"] = count_text(stats.flat);
    out["unsplittable"] = count_text(stats.unsplittable);
    out["stopped"] = stats.stopped ? "1" : "0";
  }
  return encode(out);
}

struct Measure {
  std::string failure;  // empty when the case completed
  double seconds = 0;   // the best run's CPU time
  Fields first;         // the child's report (the first mesh's analysis included)
};

struct Bench {
  int repeat = 3;
  double limit = 60;         // wall seconds a case, economy
  double speed_limit = 180;  // … speed: 10^6 triangles, on a machine that may be shared

  // One child per case. `expect` null: the runs are timed only, the mesh is not analysed.
  Measure measure(const Subject& subject, const Input& input, const Options& options,
                  const properties::Expect* expect, int runs = 0) const {
    fuzz::Limits limits;
    limits.seconds = limit;
    limits.memory_mb = 8192;
    const fuzz::ChildResult child = fuzz::run_in_child(
        [&] { return timed_runs(subject, input, options, expect, runs ? runs : repeat, limit); },
        limits);
    Measure m;
    if (child.status == fuzz::ChildResult::Status::timed_out) {
      char text[64];
      std::snprintf(text, sizeof text, "did not finish in %g s", limit);
      m.failure = text;
    } else if (child.status != fuzz::ChildResult::Status::completed) {
      m.failure = child.describe();
    } else {
      m.first = decode(child.payload);
      m.seconds = number(m.first, "seconds");
    }
    return m;
  }
};

// ---- printing -------------------------------------------------------------------------------

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// Three significant digits down to the microsecond, one decimal above 100 ms.
std::string milliseconds(double seconds) {
  const double ms = seconds * 1e3;
  return fixed(ms, ms < 1 ? 3 : ms < 10 ? 2 : 1);
}

std::string angles_cell(const Measure& m) {
  if (!m.failure.empty()) return "—";
  const std::string kept = fixed(number(m.first, "min_kept"), 2);
  return (m.first.at("capped") == "1" ? "≤ " : "") + kept + " / " +
         fixed(number(m.first, "min_all"), 2);
}

std::string check_cell(const Measure& m) {
  if (!m.failure.empty()) return m.failure;
  const std::string excused = m.first.at("excused_note");
  const std::string tail = excused == "0" ? "" : " (" + excused + " excused)";
  const std::string violations = m.first.at("violations");
  if (violations == "0") return "OK" + tail;
  return violations + " violations: " + m.first.at("violated") + tail;
}

std::string time_cell(const Measure& m, int repeat) {
  if (!m.failure.empty()) return m.failure;
  const int runs = static_cast<int>(number(m.first, "runs"));
  return milliseconds(m.seconds) +
         (runs < repeat ? " (" + std::to_string(runs) + (runs == 1 ? " run)" : " runs)") : "");
}

// Notes for a case: refine's own account when something was left, the check's first
// violation, and any disagreement between the note's excused count and the one derived here.
void collect_notes(const std::string& where, const std::string& name, const Measure& m,
                   std::vector<std::string>& notes) {
  if (!m.failure.empty()) return;
  const Fields& f = m.first;
  std::string left;
  for (const char* key : {"corners", "flat", "unplaceable", "unsplittable"})
    if (f.count(key) && f.at(key) != "0") left += std::string(left.empty() ? "" : ", ") + key +
                                                   " " + f.at(key);
  if (f.count("stopped") && f.at("stopped") == "1") left += (left.empty() ? "" : ", ") +
                                                          std::string("stopped at max_steiner");
  if (!left.empty()) notes.push_back(where + ", " + name + ": triangles left by refine: " + left);
  if (f.at("violations") != "0")
    notes.push_back(where + ", " + name + ": first violation: " + f.at("first_violation"));
  if (f.at("capped") == "0" && f.at("excused_note") != f.at("excused_derived"))
    notes.push_back(where + ", " + name + ": the check's note excuses " + f.at("excused_note") +
                    " triangles, below the bound in double and not flagged: " +
                    f.at("excused_derived"));
}

struct NamedInput {
  std::string name;
  Input input;
};

void economy(const Bench& bench, const std::vector<NamedInput>& inputs, const Subject& ours,
             const Subject& peer) {
  std::printf("\n### Economy: Steiner points for an angle bound (no area bound)\n\n");
  std::printf("Smallest angle: outside the triangles the check excuses / of all triangles "
              "(degrees, double). Check: the exact `quality` check with the bound. Time: CPU "
              "time, best of %d, ms (the machine may be shared). Limit %g s a case.\n\n",
              bench.repeat, bench.limit);
  std::printf("| input | bound | refine Steiner | cgal-mesh Steiner | refine / cgal | "
              "refine min angle | cgal-mesh min angle | refine check | cgal-mesh check | "
              "refine (ms) | cgal-mesh (ms) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---|---|---:|---:|\n");
  std::vector<std::string> notes;
  for (const auto& [name, input] : inputs)
    for (double bound : {20.0, 25.0, 30.0, 33.0, 34.0}) {
      Options options;
      options.min_angle_deg = bound;
      options.max_area = 0;
      properties::Expect expect;
      expect.kind = properties::Expectation::quality;
      expect.min_angle_deg = bound;
      const Measure mine = bench.measure(ours, input, options, &expect);
      const Measure theirs = bench.measure(peer, input, options, &expect);
      auto steiner = [](const Measure& m) {
        return m.failure.empty() ? m.first.at("steiner") : std::string("—");
      };
      std::string ratio = "—";
      if (mine.failure.empty() && theirs.failure.empty() && number(theirs.first, "steiner") > 0)
        ratio = fixed(number(mine.first, "steiner") / number(theirs.first, "steiner"), 2);
      std::printf("| %s | %g° | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
                  bound, steiner(mine).c_str(), steiner(theirs).c_str(), ratio.c_str(),
                  angles_cell(mine).c_str(), angles_cell(theirs).c_str(),
                  check_cell(mine).c_str(), check_cell(theirs).c_str(), time_cell(mine, bench.repeat).c_str(),
                  time_cell(theirs, bench.repeat).c_str());
      std::fflush(stdout);
      const std::string where = name + " " + fixed(bound, 0) + "°";
      collect_notes(where, ours.name, mine, notes);
      collect_notes(where, peer.name, theirs, notes);
    }
  if (!notes.empty()) std::printf("\n");
  for (const auto& note : notes) std::printf("- %s\n", note.c_str());
}

// The area bound for about 10^6 refine triangles: halved from 2^-6 (each halving about doubles
// the triangles) until refine makes at least 10^6 / √2.
double area_for_a_million(const Bench& bench, const Input& input, const Subject& ours) {
  Options options;
  options.min_angle_deg = 20;
  options.max_steiner = 10'000'000;
  for (double area = 0x1p-6; area > 0x1p-30; area /= 2) {
    options.max_area = area;
    const Measure m = bench.measure(ours, input, options, nullptr, 1);
    if (!m.failure.empty()) {
      std::printf("refine failed while the area bound was searched (max_area %g): %s\n", area,
                  m.failure.c_str());
      return 0;
    }
    if (number(m.first, "triangles") >= 1e6 / std::sqrt(2.0)) return area;
  }
  return 0;
}

void speed(Bench bench, const Input& input, const Subject& ours, const Subject& peer) {
  bench.limit = bench.speed_limit;
  const double area = area_for_a_million(bench, input, ours);
  if (area == 0) return;
  std::printf("\n### Speed: square-hole, bound 20°, max_area %s (halved from 2^-6 until refine "
              "makes at least 10^6/√2 triangles)\n\n",
              format_double(area).c_str());
  std::printf("cgal-mesh gets the area through its adapter as an edge bound sqrt(4·A/√3). "
              "Times: best of %d, ms, CPU and wall; ns per triangle from the CPU time. Peak "
              "memory: the heap high-water of a run above the heap in use before it, MB. Limit %g s "
              "a case.\n\n",
              bench.repeat, bench.limit);
  std::printf("| subject | triangles | CPU (ms) | wall (ms) | ns / triangle | "
              "ns per triangle, refine / cgal | peak memory (MB) | check |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---|\n");
  Options options;
  options.min_angle_deg = 20;
  options.max_area = area;
  options.max_steiner = 10'000'000;
  properties::Expect expect;
  expect.kind = properties::Expectation::quality;
  expect.min_angle_deg = 20;
  expect.max_area = area;
  const Measure mine = bench.measure(ours, input, options, &expect);
  const Measure theirs = bench.measure(peer, input, options, &expect);
  auto per_triangle = [](const Measure& m) {
    return m.seconds * 1e9 / number(m.first, "triangles");
  };
  std::string ratio = "—";
  if (mine.failure.empty() && theirs.failure.empty())
    ratio = fixed(per_triangle(mine) / per_triangle(theirs), 2);
  for (const Measure* m : {&mine, &theirs}) {
    const std::string name = (m == &mine ? ours : peer).name;
    if (!m->failure.empty()) {
      std::printf("| %s | — | %s | — | — | %s | — | %s |\n", name.c_str(), m->failure.c_str(),
                  m == &mine ? ratio.c_str() : "", m->failure.c_str());
      continue;
    }
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
                m->first.at("triangles").c_str(), time_cell(*m, bench.repeat).c_str(),
                milliseconds(number(m->first, "wall_seconds")).c_str(),
                fixed(per_triangle(*m), 0).c_str(), m == &mine ? ratio.c_str() : "",
                fixed(number(m->first, "peak_kb") / 1024, 0).c_str(), check_cell(*m).c_str());
  }
  std::vector<std::string> notes;
  collect_notes("speed", ours.name, mine, notes);
  collect_notes("speed", peer.name, theirs, notes);
  if (!notes.empty()) std::printf("\n");
  for (const auto& note : notes) std::printf("- %s\n", note.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  Bench bench;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_refine: %s needs a value\n", flag.c_str());
      return 2;
    }
    const std::string value = argv[++i];
    if (flag == "--repeat") {
      bench.repeat = std::max(1, std::atoi(value.c_str()));
    } else if (flag == "--limit") {
      bench.limit = std::max(1.0, std::atof(value.c_str()));
    } else if (flag == "--speed-limit") {
      bench.speed_limit = std::max(1.0, std::atof(value.c_str()));
    } else if (flag == "--only" && (value == "economy" || value == "speed")) {
      only = value;
    } else if (flag == "--write-inputs") {
      const std::filesystem::path dir = value;
      write_input(dir / "square-hole.poly", square_with_hole());
      write_input(dir / "spike-5deg.poly", spike());
      return 0;
    } else {
      std::fprintf(stderr, "bench_refine: unknown option %s %s\n", flag.c_str(), value.c_str());
      return 2;
    }
  }
  const Implementation* cgal = find_implementation("cgal-mesh");
  if (!cgal) {
    std::fprintf(stderr, "bench_refine: the registry lacks cgal-mesh\n");
    return 2;
  }
  const Subject ours{"refine", [](const Input& in, const Options& o, impl::RefineStats* s) {
                       return impl::refine(in, o, s);
                     }};
  const Subject peer{"cgal-mesh", [cgal](const Input& in, const Options& o, impl::RefineStats*) {
                       return cgal->triangulate(in, o);
                     }};
  const auto start = Clock::now();
  std::vector<NamedInput> inputs = {{"square-hole", square_with_hole()},
                                    {"spike-5deg", spike()},
                                    {"star-10000", star_polygon(10'000, 1)}};
  for (const auto& [name, input] : inputs)
    std::printf("%s: %zu points, %zu segments, smallest input angle %.4f°\n", name.c_str(),
                input.points.size(), input.segments.size(), smallest_input_angle(input));
  if (smallest_input_angle(inputs[2].input) < 60) {
    std::fprintf(stderr, "bench_refine: star-10000 has an input angle below 60°\n");
    return 1;
  }
  if (only != "speed") economy(bench, inputs, ours, peer);
  if (only != "economy") speed(bench, inputs[0].input, ours, peer);
  std::printf("\nTotal run time: %.0f s\n",
              std::chrono::duration<double>(Clock::now() - start).count());
  return 0;
}
