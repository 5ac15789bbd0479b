// Benchmark: our Delaunay triangulators side by side with CGAL and Qhull, in one run on the same
// points: the table of `circumspect bench` (bench/measure.h measures: ns/point from the best
// CPU time, the ratio to CGAL, the growth from the previous size, the peak heap bytes per point,
// the exact `dt` check of every mesh), then Lawson's flip counts of `flip`, which only this
// program can print (they come from impl/flip's own statistics).
//
//   bench_triangulate [--impl a,b,...] [--family uniform,grid] [--n 10000,100000,1000000]
//                     [--repeat R]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/heap.h"
#include "bench/measure.h"
#include "fuzz/generators.h"
#include "impl/flip/flip.h"

namespace {

using namespace circumspect;

// Lawson's flip count is the number that says how the flip algorithm grows (issue: report it).
void flip_counts(const std::vector<std::string>& families, const std::vector<std::size_t>& sizes) {
  std::printf("\n| family | n | flips | flips/point | incircle tests/point | sweep (ms) | flips (ms) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& family : families) {
    for (std::size_t n : sizes) {
      Input input = fuzz::find_family(family)->generate(n, 1);
      impl::FlipStats stats;
      impl::flip(input, {}, &stats);
      double points = double(stats.points);
      std::printf("| %s | %llu | %llu | %.2f | %.2f | %.1f | %.1f |\n", family.c_str(),
                  (unsigned long long)stats.points, (unsigned long long)stats.flips,
                  double(stats.flips) / points, double(stats.incircle_tests) / points,
                  stats.sweep_seconds * 1e3, stats.flip_seconds * 1e3);
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  bench::keep_freed_memory();
  bench::Config config;
  config.impls = {"bowyer-watson", "dnc", "flip", "sweep", "lift", "cgal", "qhull"};
  config.families = {"uniform", "grid"};
  config.sizes = {10'000, 100'000, 1'000'000};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--impl") config.impls = bench::split_list(value);
    else if (flag == "--family") config.families = bench::split_list(value);
    else if (flag == "--n") {
      config.sizes.clear();
      for (const auto& s : bench::split_list(value))
        config.sizes.push_back(std::strtoull(s.c_str(), nullptr, 10));
    } else if (flag == "--repeat") config.limits.repeat = std::max(1, std::atoi(value.c_str()));
    else {
      std::fprintf(stderr, "bench_triangulate: unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  try {
    for (const bench::Table& table : bench::run(config, [](const std::string& line) {
           std::fprintf(stderr, "%s\n", line.c_str());
         }))
      std::printf("%s\n", bench::markdown(table).c_str());
  } catch (const bench::BenchError& e) {
    std::fprintf(stderr, "bench_triangulate: %s\n", e.what());
    return 2;
  }
  if (std::find(config.impls.begin(), config.impls.end(), "flip") != config.impls.end()) {
    std::vector<std::size_t> flip_sizes = {1000};
    for (std::size_t n : config.sizes) if (n > 1000) flip_sizes.push_back(n);
    flip_counts(config.families, flip_sizes);
  }
  return 0;
}
