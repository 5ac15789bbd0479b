// The algebraic laws of kernel.h, for the kernels that must obey them exactly: permutations,
// translation by exact vectors, scaling by 2^k. Checked on near-degenerate and extreme queries,
// where a kernel that is not exact would break them.
#include <catch2/catch.hpp>

#include "predicates/kernel.h"
#include "predicates/tests/families.h"

using circumspect::Point;
using circumspect::predicates::Exact;
using circumspect::predicates::Robust;
namespace t = circumspect::test;

namespace {

std::vector<t::Family> law_families() {
  auto k = t::kettner_orient();
  k.triples.resize(20000);
  return {k,
          t::kettner_incircle(),
          t::lattice_cocircular(32045, 2000, 31),
          t::rounded_circle(5000, 32),
          t::inexact_degenerate(3000, 30, 33),
          t::inexact_degenerate(2000, 600, 34),
          t::extreme_mix(5000, 35),
          t::offset_2_40(2000, 36),
          t::random_bits(5000, 37)};
}

template <class K>
std::size_t permutation_violations(const t::Family& f) {
  std::size_t bad = 0;
  for (const auto& [a, b, c] : f.triples) {
    const int s = K::orient2d(a, b, c);
    bad += K::orient2d(b, c, a) != s || K::orient2d(c, a, b) != s || K::orient2d(b, a, c) != -s ||
           K::orient2d(a, c, b) != -s;
  }
  for (const auto& [a, b, c, d] : f.quads) {
    const int s = K::incircle(a, b, c, d);
    bad += K::incircle(b, a, c, d) != -s || K::incircle(b, c, a, d) != s ||
           K::incircle(a, b, d, c) != -s || K::incircle(d, a, b, c) != -s ||
           K::orient3d_lifted(a, b, c, d) != s;
  }
  return bad;
}

template <class K>
std::size_t translation_violations(const t::Family& f, const Point& v, std::size_t& tried) {
  std::size_t bad = 0;
  for (const auto& q : f.triples) {
    t::Triple m;
    if (!t::translate_exactly(q, v, m)) continue;
    ++tried;
    bad += K::orient2d(m[0], m[1], m[2]) != K::orient2d(q[0], q[1], q[2]);
  }
  for (const auto& q : f.quads) {
    t::Quad m;
    if (!t::translate_exactly(q, v, m)) continue;
    ++tried;
    bad += K::incircle(m[0], m[1], m[2], m[3]) != K::incircle(q[0], q[1], q[2], q[3]);
  }
  return bad;
}

template <class K>
std::size_t scaling_violations(const t::Family& f, int k, std::size_t& tried) {
  std::size_t bad = 0;
  for (const auto& q : f.triples) {
    t::Triple m;
    if (!t::scale_exactly(q, k, m)) continue;
    ++tried;
    bad += K::orient2d(m[0], m[1], m[2]) != K::orient2d(q[0], q[1], q[2]);
  }
  for (const auto& q : f.quads) {
    t::Quad m;
    if (!t::scale_exactly(q, k, m)) continue;
    ++tried;
    bad += K::incircle(m[0], m[1], m[2], m[3]) != K::incircle(q[0], q[1], q[2], q[3]);
  }
  return bad;
}

}  // namespace

TEMPLATE_TEST_CASE("sign laws under permutation", "[predicates][laws]", Robust, Exact) {
  for (const auto& f : law_families()) {
    INFO(f.name);
    CHECK(permutation_violations<TestType>(f) == 0);
  }
}

TEMPLATE_TEST_CASE("signs are invariant under exact translation", "[predicates][laws]", Robust,
                   Exact) {
  const Point vectors[] = {{1, -1}, {0.25, 0.125}, {-3, 1024}, {0x1p-40, 0x1p-45},
                           {0x1p30, -0x1p31}, {1e-300, 0}, {0, -0x1p1000}, {0x1p-1074, 0x1p-1070}};
  // Random bit patterns and wide exponent ranges rarely admit an exact translation; the other
  // families do, and the total must be substantial.
  std::size_t tried = 0;
  for (const auto& f : law_families()) {
    for (const Point& v : vectors) {
      INFO(f.name << " translated by " << v.x << ", " << v.y);
      CHECK(translation_violations<TestType>(f, v, tried) == 0);
    }
  }
  CHECK(tried > 50000);
}

TEMPLATE_TEST_CASE("signs are invariant under scaling by 2^k", "[predicates][laws]", Robust,
                   Exact) {
  for (const auto& f : law_families()) {
    std::size_t tried = 0;
    for (int k : {-1074, -1060, -1030, -1000, -700, -400, -53, -1, 1, 53, 400, 700, 1000, 1020}) {
      INFO(f.name << " scaled by 2^" << k);
      CHECK(scaling_violations<TestType>(f, k, tried) == 0);
    }
    INFO(f.name);
    CHECK(tried > 0);
  }
}
