#pragma once
// The subcommands of `circumspect` (CLI.md). Each returns the process exit status:
// 0 success, 1 a finding, 2 bad usage or unreadable input, 3 an implementation failed.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/options.h"

namespace circumspect::cli {

enum Exit : int { ok = 0, finding = 1, usage = 2, impl_failed = 3 };

int run_impls();

struct TriangulateArgs {
  std::string impl = "cgal";
  std::string input, outbase;
  Options options;
};
int run_triangulate(const TriangulateArgs& args);

struct CheckArgs {
  std::string input, meshbase;
  std::string expect = "dt";
  double min_angle_deg = 0, max_area = 0;
  bool json = false;
};
int run_check(const CheckArgs& args);

struct GenArgs {
  std::string family, output;
  std::size_t n = 100;
  uint64_t seed = 1;
  bool list = false;
};
int run_gen(const GenArgs& args);

}  // namespace circumspect::cli
