#pragma once
// The random stream of every generator family (generators.h): std::mt19937_64, with doubles and
// integers made from its bits directly, not through the library's distributions, whose
// algorithms are unspecified. So the same (family, n, seed) gives the same input everywhere.

#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace circumspect::fuzz::detail {

class Stream {
 public:
  explicit Stream(uint64_t seed) : rng_(seed) {}
  double unit() { return double(rng_() >> 11) * 0x1p-53; }  // [0, 1), 53 random bits
  uint64_t below(uint64_t n) { return n == 0 ? 0 : rng_() % n; }
  int64_t between(int64_t lo, int64_t hi) { return lo + int64_t(below(uint64_t(hi - lo + 1))); }
  bool coin() { return rng_() & 1; }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace circumspect::fuzz::detail
