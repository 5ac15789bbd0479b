// Benchmark: the full `dt` check of a triangulation against the time CGAL takes to build it,
// in one run on the same points (issue: the check must cost at most half of the build).
//   bench_check [N...]        default N = 1000000, uniform points in [0,1)^2
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz/generators.h"
#include "oracle/peers/peers.h"
#include "properties/check.h"

namespace {

using namespace circumspect;
using Clock = std::chrono::steady_clock;

template <class F>
double seconds_of(F&& f) {
  auto start = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  if (sizes.empty()) sizes = {1'000'000};
  std::printf("| family | n | CGAL build (s) | dt check (s) | check / build |\n");
  std::printf("|---|---:|---:|---:|---:|\n");
  for (const char* family : {"uniform", "grid"}) {
    for (std::size_t n : sizes) {
      Input input = fuzz::find_family(family)->generate(n, 1);
      Mesh mesh;
      double build = seconds_of([&] { mesh = oracle::cgal_delaunay(input); });
      properties::Report report;
      double check = seconds_of([&] { report = properties::check(input, mesh, {}); });
      std::printf("| %s | %zu | %.3f | %.3f | %.2f |%s\n", family, n, build, check, check / build,
                  report.ok() ? "" : "  (the check FAILED: see circumspect check)");
    }
  }
  return 0;
}
