#include "bench/measure.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <map>
#include <utility>

#include "bench/heap.h"
#include "fuzz/campaign.h"
#include "fuzz/generators.h"

namespace circumspect::bench {

namespace {

double cpu_now() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string shortened(std::string text, std::size_t length) {
  if (text.size() > length) text = text.substr(0, length) + "…";
  return text;
}

}  // namespace

std::string Measurement::verdict() const {
  if (!failure.empty()) return shortened("threw: " + failure, 100);
  if (report.ok()) return "certified";
  const properties::Violation& first = report.violations.front();
  return "FLAGGED: " + first.property + ": " + shortened(first.reason, 80);
}

Measurement time_runs(const Implementation& impl, const Input& input, const Options& options,
                      const RunLimits& limits) {
  using Clock = std::chrono::steady_clock;
  Measurement m;
  m.impl = impl.name;
  m.seconds = m.wall_seconds = 1e300;
  double spent = 0;
  for (int run = 0; run < std::max(1, limits.repeat) && (run == 0 || spent < limits.seconds);
       ++run) {
    Input copy = input;
    m.mesh = Mesh{};  // freed before the run, so the high-water is this run's alone
    const long long before = heap_in_use();
    reset_heap_peak();
    const auto wall_start = Clock::now();
    const double cpu_start = cpu_now();
    try {
      m.mesh = impl.triangulate(copy, options);
    } catch (const std::exception& e) {
      m.failure = e.what();
      m.mesh = Mesh{};
      return m;
    }
    const double cpu = cpu_now() - cpu_start;
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
    if (heap_counted()) m.peak_bytes = std::max(m.peak_bytes, heap_peak() - before);
    m.seconds = std::min(m.seconds, cpu);
    m.wall_seconds = std::min(m.wall_seconds, wall);
    spent += wall;
    ++m.runs;
  }
  m.triangles = m.mesh.triangles.size();
  m.steiner = m.mesh.vertices.size() - std::min(m.mesh.vertices.size(), input.points.size());
  return m;
}

Measurement measure(const Implementation& impl, const Input& input, const Options& options,
                    const properties::Expect& expect, const RunLimits& limits) {
  Measurement m = time_runs(impl, input, options, limits);
  if (m.failure.empty()) m.report = properties::check(input, m.mesh, expect);
  return m;
}

properties::Expect expectation_for(const Implementation& impl, const Options& options) {
  properties::Expect expect;
  expect.kind = properties::parse_expectation(impl.expect);
  expect.keep_convex_hull = options.keep_convex_hull;
  if (expect.kind == properties::Expectation::quality) {
    expect.min_angle_deg = options.min_angle_deg;
    expect.max_area = options.max_area;
  }
  return expect;
}

std::string baseline_for(const Implementation& impl) {
  if (impl.expect == "cdt") return "cgal-cdt";
  if (impl.expect == "quality") return "cgal-mesh";
  return "cgal";
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    if (end > start) out.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

namespace {

// The implementations of `config`, checked, grouped into tables by baseline, each baseline
// first; tables in the order their first implementation was named.
std::vector<std::pair<Table, std::vector<const Implementation*>>> group(const Config& config) {
  std::vector<std::pair<Table, std::vector<const Implementation*>>> groups;
  for (const std::string& name : config.impls) {
    const Implementation* impl = find_implementation(name);
    if (!impl)
      throw BenchError("no implementation named '" + name + "' (see `circumspect impls`)");
    const std::string baseline = baseline_for(*impl);
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const auto& g) { return g.first.baseline == baseline; });
    if (it == groups.end()) {
      const Implementation* base = find_implementation(baseline);
      if (!base) throw BenchError("the registry lacks the baseline '" + baseline + "'");
      Table table;
      table.expect = base->expect;
      table.baseline = baseline;
      groups.push_back({table, {base}});
      it = groups.end() - 1;
    }
    if (std::find(it->second.begin(), it->second.end(), impl) == it->second.end())
      it->second.push_back(impl);
  }
  if (groups.empty()) throw BenchError("no implementation to measure");
  return groups;
}

std::string measured_line(const Row& row) {
  const Measurement& m = row.measurement;
  char text[256];
  if (!m.failure.empty())
    std::snprintf(text, sizeof text, "bench: %s n=%zu %s: %s", row.family.c_str(), row.points,
                  m.impl.c_str(), m.verdict().c_str());
  else
    std::snprintf(text, sizeof text, "bench: %s n=%zu %s: %.3f s CPU, best of %d, %s",
                  row.family.c_str(), row.points, m.impl.c_str(), m.seconds, m.runs,
                  m.verdict().c_str());
  return text;
}

}  // namespace

std::vector<Table> run(const Config& config,
                       const std::function<void(const std::string&)>& progress) {
  auto groups = group(config);
  std::vector<const fuzz::Family*> families;
  for (const std::string& name : config.families) {
    const fuzz::Family* family = fuzz::find_family(name);
    if (!family) throw BenchError("no family named '" + name + "' (see `circumspect gen --list`)");
    families.push_back(family);
  }
  if (families.empty()) throw BenchError("no family to measure");
  if (config.sizes.empty()) throw BenchError("no size to measure");

  std::vector<Table> tables;
  for (auto& [table, impls] : groups) {
    for (const fuzz::Family* family : families) {
      if (!fuzz::family_applies(*family, table.expect)) continue;
      std::map<std::string, double> previous;  // implementation → seconds at the previous size
      for (std::size_t n : config.sizes) {
        const Input input = family->generate(n, config.seed);
        try {
          impls.front()->triangulate(input, config.options);  // warm-up, untimed
        } catch (const std::exception&) {
          // The measurement below records it.
        }
        double base_seconds = -1;
        for (const Implementation* impl : impls) {
          Row row;
          row.family = std::string(family->name);
          row.points = input.points.size();
          row.segments = input.segments.size();
          row.measurement = measure(*impl, input, config.options,
                                    expectation_for(*impl, config.options), config.limits);
          const Measurement& m = row.measurement;
          if (m.failure.empty()) {
            if (impl == impls.front()) base_seconds = m.seconds;
            if (base_seconds > 0) row.ratio = m.seconds / base_seconds;
            if (previous.count(impl->name) && previous[impl->name] > 0)
              row.growth = m.seconds / previous[impl->name];
            previous[impl->name] = m.seconds;
          } else {
            previous.erase(impl->name);
          }
          row.measurement.mesh = Mesh{};  // counted already; 10^6-point meshes add up
          if (progress) progress(measured_line(row));
          table.rows.push_back(std::move(row));
        }
      }
    }
    if (!table.rows.empty()) tables.push_back(std::move(table));
  }
  if (tables.empty()) throw BenchError("no family given applies to the implementations given");
  return tables;
}

}  // namespace circumspect::bench
