#pragma once
// Seeded generators of inputs, by family: shared by `circumspect gen`, the tests, the benchmarks
// and the campaign. Random uniform input almost never breaks a triangulator; structure
// does, so most families are degenerate on purpose, with their degeneracy exact in doubles.
//
// Deterministic: the same (family, n, seed) gives the same points on every run and machine (the
// random stream is std::mt19937_64 and doubles are made from its bits directly, not through the
// library's distributions, whose algorithms are unspecified).

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace circumspect::fuzz {

struct Family {
  std::string_view name;
  std::string_view description;
  Input (*generate)(std::size_t n, uint64_t seed);
  // A planar straight-line graph (segments, maybe hole seeds), named "pslg-…"; the others are
  // point sets. Every family gives exactly n points (except lattice-circle and nested-circles,
  // which have at most as many as their circles hold) and only valid segment indices; a PSLG
  // family's hole seeds are exactly inside their holes, on no segment.
  bool pslg = false;
};

// Every family, in a fixed order: the point sets, then the PSLGs.
const std::vector<Family>& families();

// nullptr when there is no such family.
const Family* find_family(std::string_view name);

// Every integer point of x² + y² = r² (|r| below about 2^26, so r² is exact), ordered by x:
// exactly cocircular points, many for r with many prime factors ≡ 1 mod 4 (5, 65, 32045 ...).
std::vector<Point> lattice_circle(int64_t r);

}  // namespace circumspect::fuzz
