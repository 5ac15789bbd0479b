// Benchmark: our Delaunay triangulators side by side with CGAL and Qhull, in one run on the same
// points. For each family and size it prints ns/point, the time ratio to CGAL, the growth of the
// time from the previous size, and the peak heap bytes per point; every mesh is then certified
// with the exact `dt` check (untimed), so a fast wrong answer cannot pass unnoticed.
//
//   bench_triangulate [--impl a,b,...] [--family uniform,grid] [--n 10000,100000,1000000]
//                     [--repeat R]
//
// Times are the best of R runs (default 3), after one untimed warm-up run of CGAL at each size.
// Freed memory stays in the process (mallopt below): on this project's VMs a first touch of a
// page costs about 10 us, which otherwise dominates any run at 10^6 points and charges each
// implementation for the allocator's choice to return its arrays to the kernel. The peak heap is
// measured by this binary's own malloc wrappers (every allocation of the process goes through
// them: operator new, CGAL, Qhull, GMP), as the high-water mark above the heap in use before the
// call, so it counts the triangulator's working memory and its output mesh.
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "fuzz/generators.h"
#include "impl/flip/flip.h"
#include "properties/check.h"
#include "registry/registry.h"

// ---- heap accounting: glibc's allocator under thin wrappers --------------------------------------
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long long> heap_now{0}, heap_peak{0};

void* counted(void* p) {
  if (p) {
    auto size = static_cast<long long>(malloc_usable_size(p));
    long long now = heap_now.fetch_add(size, std::memory_order_relaxed) + size;
    long long peak = heap_peak.load(std::memory_order_relaxed);
    while (now > peak && !heap_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
    }
  }
  return p;
}
void uncount(void* p) {
  if (p) heap_now.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(size_t n) { return counted(__libc_malloc(n)); }
void* calloc(size_t k, size_t n) { return counted(__libc_calloc(k, n)); }
void free(void* p) {
  uncount(p);
  __libc_free(p);
}
void* realloc(void* p, size_t n) {
  uncount(p);
  return counted(__libc_realloc(p, n));
}
void* memalign(size_t a, size_t n) { return counted(__libc_memalign(a, n)); }
void* aligned_alloc(size_t a, size_t n) { return counted(__libc_memalign(a, n)); }
int posix_memalign(void** out, size_t a, size_t n) {
  void* p = counted(__libc_memalign(a, n));
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}

namespace {

using namespace circumspect;
using Clock = std::chrono::steady_clock;

std::vector<std::string> split(const std::string& list) {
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

struct Measure {
  double seconds = 0;
  long long peak_bytes = 0;
  std::string verdict;  // "certified", "FLAGGED: ...", "threw: ..."
};

Measure measure(const Implementation& impl, const Input& input, int repeat) {
  Measure m;
  m.seconds = 1e300;
  Mesh mesh;
  for (int r = 0; r < repeat; ++r) {
    mesh = Mesh{};
    long long before = heap_now.load();
    heap_peak.store(before);
    auto start = Clock::now();
    try {
      mesh = impl.triangulate(input, {});
    } catch (const std::exception& e) {
      m.verdict = std::string("threw: ") + e.what();
      m.verdict = m.verdict.substr(0, 100);
      return m;
    }
    m.seconds = std::min(m.seconds, std::chrono::duration<double>(Clock::now() - start).count());
    m.peak_bytes = heap_peak.load() - before;
  }
  properties::Report report = properties::check(input, mesh, {});
  m.verdict = report.ok() ? "certified"
                          : "FLAGGED: " + report.violations[0].property + ": " +
                                report.violations[0].reason.substr(0, 80);
  return m;
}

}  // namespace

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

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, -1);
  std::vector<std::string> impls, families = {"uniform", "grid"};
  std::vector<std::size_t> sizes = {10'000, 100'000, 1'000'000};
  int repeat = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--impl") impls = split(value);
    else if (flag == "--family") families = split(value);
    else if (flag == "--n") {
      sizes.clear();
      for (const auto& s : split(value)) sizes.push_back(std::strtoull(s.c_str(), nullptr, 10));
    } else if (flag == "--repeat") repeat = std::atoi(value.c_str());
    else {
      std::fprintf(stderr, "bench_triangulate: unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  if (impls.empty()) {
    for (const auto& impl : implementations())
      if (impl.kind == ImplKind::dt) impls.push_back(impl.name);
    impls.push_back("qhull");
  }
  const Implementation* cgal = find_implementation("cgal");
  for (const auto& name : impls) {
    if (!find_implementation(name)) {
      std::fprintf(stderr, "bench_triangulate: no implementation '%s'\n", name.c_str());
      return 2;
    }
  }
  for (const auto& family : families) {
    if (!fuzz::find_family(family)) {
      std::fprintf(stderr, "bench_triangulate: no family '%s'\n", family.c_str());
      return 2;
    }
  }

  std::printf("| family | n | implementation | ns/point | / CGAL | growth from previous n | peak bytes/point | verdict |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---|\n");
  for (const auto& family : families) {
    std::map<std::string, double> previous;  // implementation → seconds at the previous size
    for (std::size_t n : sizes) {
      Input input = fuzz::find_family(family)->generate(n, 1);
      int r = repeat > 0 ? repeat : 3;
      cgal->triangulate(input, {});  // warm-up: the heap grows to its working size once
      Measure base = measure(*cgal, input, r);
      std::vector<std::pair<std::string, Measure>> rows = {{"cgal", base}};
      for (const auto& name : impls)
        if (name != "cgal") rows.emplace_back(name, measure(*find_implementation(name), input, r));
      for (const auto& [name, m] : rows) {
        double points = double(input.points.size());
        if (m.verdict.rfind("threw", 0) == 0) {
          std::printf("| %s | %zu | %s | | | | | %s |\n", family.c_str(), input.points.size(),
                      name.c_str(), m.verdict.c_str());
          previous.erase(name);
          continue;
        }
        char growth[32] = "";
        if (previous.count(name))
          std::snprintf(growth, sizeof growth, "%.2f", m.seconds / previous[name]);
        std::printf("| %s | %zu | %s | %.0f | %.2f | %s | %.0f | %s |\n", family.c_str(),
                    input.points.size(), name.c_str(), m.seconds * 1e9 / points,
                    m.seconds / base.seconds, growth, double(m.peak_bytes) / points,
                    m.verdict.c_str());
        std::fflush(stdout);
        previous[name] = m.seconds;
      }
    }
  }
  if (std::find(impls.begin(), impls.end(), "flip") != impls.end()) {
    std::vector<std::size_t> flip_sizes = {1000};
    for (std::size_t n : sizes) if (n > 1000) flip_sizes.push_back(n);
    flip_counts(families, flip_sizes);
  }
  return 0;
}
