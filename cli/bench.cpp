// `circumspect bench`: parsing the lists and printing the tables; the measuring is bench/measure.h.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>

#include "bench/heap.h"
#include "bench/measure.h"
#include "cli/commands.h"
#include "registry/registry.h"

namespace circumspect::cli {

namespace {

// Every dt implementation of ours, then the dt peers: what bench_triangulate has always compared.
std::vector<std::string> default_impls() {
  std::vector<std::string> names;
  for (const auto& impl : implementations())
    if (impl.kind == ImplKind::dt || (impl.kind == ImplKind::peer && impl.expect == "dt"))
      names.push_back(impl.name);
  return names;
}

std::vector<std::string> impl_names(const std::string& list) {
  if (list.empty()) return default_impls();
  if (list == "all") {
    std::vector<std::string> names;
    for (const auto& impl : implementations()) names.push_back(impl.name);
    return names;
  }
  return bench::split_list(list);
}

// false when an entry is not a whole decimal number of points.
bool parse_sizes(const std::string& list, std::vector<std::size_t>& sizes) {
  for (const std::string& item : bench::split_list(list)) {
    char* end = nullptr;
    const unsigned long long n = std::strtoull(item.c_str(), &end, 10);
    if (item.empty() || item[0] == '-' || *end != '\0' || n > 100'000'000) return false;
    sizes.push_back(static_cast<std::size_t>(n));
  }
  return !sizes.empty();
}

}  // namespace

int run_bench(const BenchArgs& args) {
  bench::Config config;
  config.impls = impl_names(args.impls);
  config.families = bench::split_list(args.families);
  if (!parse_sizes(args.sizes, config.sizes)) {
    std::cerr << "circumspect: --n wants point counts separated by commas, got '" << args.sizes
              << "'\n";
    return usage;
  }
  config.seed = args.seed;
  config.options = args.options;
  config.limits.repeat = args.repeat;
  config.limits.seconds = args.seconds;

  bench::keep_freed_memory();
  const auto start = std::chrono::steady_clock::now();
  // Progress only once the run has lasted: a quick comparison prints just its table.
  auto progress = [&](const std::string& line) {
    if (args.quiet) return;
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(2))
      std::cerr << line << std::endl;
  };
  std::vector<bench::Table> tables;
  try {
    tables = bench::run(config, progress);
  } catch (const bench::BenchError& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  bool threw = false, flagged = false;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    if (i > 0) std::cout << '\n';
    std::cout << (args.markdown ? bench::markdown(tables[i]) : bench::text(tables[i]));
    for (const bench::Row& row : tables[i].rows) {
      threw = threw || !row.measurement.failure.empty();
      flagged = flagged || (row.measurement.failure.empty() && !row.measurement.certified());
    }
  }
  if (!bench::heap_counted())
    std::cerr << "note: this build does not count the heap (AddressSanitizer): no peak memory\n";
  return threw ? impl_failed : flagged ? finding : ok;
}

}  // namespace circumspect::cli
