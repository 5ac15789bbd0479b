// Benchmark: the constrained triangulator `cdt` side by side with CGAL's constrained Delaunay
// triangulation (`cgal-cdt`), in one run on the same PSLG. For each input it prints the best of
// R runs (default 5) of each (CPU time, measured by bench/measure.h), the ratio cdt / cgal-cdt,
// segments per second (input segments over the whole triangulation time, points included, as a
// user sees it), and cdt's own split of the time into points and segments; both meshes are then
// certified with the exact `cdt` check (untimed), so a fast wrong answer cannot pass unnoticed.
//
//   bench_cdt [--family pslg-points-segments,pslg-star-polygon] [--n 100000] [--repeat R]
//             [--convex-hull]
//
// The two inputs are the defaults: 10^5 uniform points with 10^4 non-crossing segments
// (pslg-points-segments) and a simple polygon of 10^5 vertices (pslg-star-polygon).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/heap.h"
#include "bench/measure.h"
#include "fuzz/generators.h"
#include "impl/cdt/cdt.h"
#include "registry/registry.h"

using namespace circumspect;

int main(int argc, char** argv) {
  bench::keep_freed_memory();
  std::vector<std::string> families = {"pslg-points-segments", "pslg-star-polygon"};
  std::vector<std::size_t> sizes = {100'000};
  bench::RunLimits limits;
  limits.repeat = 5;
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--convex-hull") {
      options.keep_convex_hull = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_cdt: %s needs a value\n", flag.c_str());
      return 2;
    }
    const std::string value = argv[++i];
    if (flag == "--family") {
      families = bench::split_list(value);
    } else if (flag == "--n") {
      sizes.clear();
      for (const auto& s : bench::split_list(value))
        sizes.push_back(std::strtoull(s.c_str(), nullptr, 10));
    } else if (flag == "--repeat") {
      limits.repeat = std::max(1, std::atoi(value.c_str()));
    } else {
      std::fprintf(stderr, "bench_cdt: unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  const Implementation* ours = find_implementation("cdt");
  const Implementation* cgal = find_implementation("cgal-cdt");
  if (!ours || !cgal) {
    std::fprintf(stderr, "bench_cdt: the registry lacks cdt or cgal-cdt\n");
    return 2;
  }
  for (const auto& f : families)
    if (!fuzz::find_family(f)) {
      std::fprintf(stderr, "bench_cdt: no family '%s'\n", f.c_str());
      return 2;
    }

  std::printf("| input | points | segments | cgal-cdt (ms) | cdt (ms) | cdt / cgal-cdt | "
              "cdt segments/s | cdt points (ms) | cdt segments (ms) | Steiner | verdicts |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const auto& family : families) {
    for (std::size_t n : sizes) {
      const Input input = fuzz::find_family(family)->generate(n, 1);
      cgal->triangulate(input, options);  // warm-up: the heap grows to its working size once
      const bench::Measurement base =
          bench::measure(*cgal, input, options, bench::expectation_for(*cgal, options), limits);
      const bench::Measurement mine =
          bench::measure(*ours, input, options, bench::expectation_for(*ours, options), limits);
      impl::CdtStats stats;
      impl::cdt(input, options, &stats);
      const double segments = static_cast<double>(input.segments.size());
      std::printf("| %s | %zu | %zu | %.1f | %.1f | %.2f | %.0f | %.1f | %.1f | %llu | %s; %s |\n",
                  family.c_str(), input.points.size(), input.segments.size(),
                  base.seconds * 1e3, mine.seconds * 1e3, mine.seconds / base.seconds,
                  segments / mine.seconds, stats.point_seconds * 1e3,
                  stats.segment_seconds * 1e3, static_cast<unsigned long long>(stats.steiner),
                  base.verdict().c_str(), mine.verdict().c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
