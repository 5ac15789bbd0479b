#pragma once
// The subcommands of `circumspect` (CLI.md). Each returns the process exit status:
// 0 success, 1 a finding, 2 bad usage or unreadable input, 3 an implementation failed.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/options.h"

namespace circumspect::cli {

enum Exit : int { ok = 0, finding = 1, usage = 2, impl_failed = 3 };

int run_impls();

struct TriangulateArgs {
  std::string impl = "cgal";
  std::string input, outbase;
  Options options;
  bool no_steiner = false;  // --no-steiner: options.allow_steiner = false
};
int run_triangulate(const TriangulateArgs& args);

struct CheckArgs {
  std::string input, meshbase;
  std::string expect = "dt";
  double min_angle_deg = 0, max_area = 0;
  bool keep_convex_hull = false;  // --convex-hull: the domain is the whole hull minus the holes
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

struct RunArgs {
  std::string impls;                     // comma list, "all", or empty (ours)
  Kernel kernel = Kernel::robust;
  std::vector<std::string> corpus;       // default: the bundled corpus
  bool no_corpus = false;
  std::string families;                  // comma list, "all", or empty (all)
  std::string sizes;                     // comma list; empty = the default ladder
  double seconds = 150;
  double case_seconds = 20;
  std::size_t memory_mb = 4096;
  unsigned jobs = 0;
  std::string shard;                     // "I/N", 1-based
  std::string expect;                    // what an exec: subject's meshes claim; empty = dt
  std::string json, junit, report, save;
  bool no_shrink = false, no_save = false, quiet = false;
};
int run_run(const RunArgs& args);

struct ShrinkArgs {
  std::string input, impl, output, expect;
  Kernel kernel = Kernel::robust;
  double seconds = 60;
  double case_seconds = 20;
};
int run_shrink(const ShrinkArgs& args);

struct RenderArgs {
  std::string input, meshbase, output, expect = "dt", layout = "auto";
  double min_angle_deg = 0, max_area = 0;
};
int run_render(const RenderArgs& args);

struct CorpusArgs {
  std::vector<std::string> units;
  std::string output;
  std::size_t max_points = 64;
  bool pslg = false;  // units of fuzz_cdt*: .poly files
};
int run_corpus_readable(const CorpusArgs& args);

struct BenchArgs {
  std::string impls;                            // comma list, "all", or empty (the dt ones)
  std::string sizes = "10000,100000,1000000";   // comma list
  std::string families = "uniform,grid";        // comma list
  uint64_t seed = 1;
  int repeat = 3;
  double seconds = 10;                          // no further run once the runs took this long
  Options options;                              // --min-angle, --max-area, --convex-hull
  bool markdown = false, quiet = false;
};
int run_bench(const BenchArgs& args);

}  // namespace circumspect::cli
