// Robust and Exact against the oracle (independent code: Boost integers) on every family, and on
// the families scaled by 2^k from deep in the subnormals up to near overflow.
#include <catch2/catch.hpp>

#include "predicates/kernel.h"
#include "predicates/tests/check.h"

using circumspect::predicates::Exact;
using circumspect::predicates::Robust;
namespace t = circumspect::test;

namespace {

std::vector<t::Family> base_families() {
  return {t::uniform(20000, 1),
          t::kettner_orient(),
          t::kettner_incircle(),
          t::lattice_cocircular(65, 2000, 2),
          t::lattice_cocircular(32045, 2000, 3),
          t::lattice_perturbed(5000, 19),
          t::rounded_circle(20000, 4),
          t::extreme_mix(20000, 5),
          t::offset_2_40(5000, 6),
          t::inexact_degenerate(5000, 30, 7),
          t::inexact_degenerate(5000, 300, 8),
          t::inexact_degenerate(2000, 1000, 9),
          t::rounded_curves(20000, 17),
          t::random_bits(20000, 10)};
}

// Every n-th query of f: the scaled runs need variety more than volume.
t::Family thinned(const t::Family& f, std::size_t n) {
  t::Family out{f.name, {}, {}};
  for (std::size_t i = 0; i < f.triples.size(); i += n) out.triples.push_back(f.triples[i]);
  for (std::size_t i = 0; i < f.quads.size(); i += n) out.quads.push_back(f.quads[i]);
  return out;
}

std::vector<t::Family> scalable_families() {
  return {thinned(t::kettner_orient(), 16), thinned(t::kettner_incircle(), 4),
          t::lattice_cocircular(65, 500, 11), t::lattice_cocircular(32045, 500, 12),
          t::rounded_circle(1000, 13),        t::inexact_degenerate(1000, 20, 14),
          t::offset_2_40(500, 15),            t::uniform(1000, 16),
          t::lattice_perturbed(1000, 18)};
}

constexpr int kScales[] = {-1073, -1070, -1060, -1040, -1022, -1021, -1000, -900, -700, -500,
                           -300,  -100,  -60,   60,    100,   300,   500,   700,  900,  950,
                           1000,  1010};

}  // namespace

TEMPLATE_TEST_CASE("agrees with the oracle on every family", "[predicates]", Robust, Exact) {
  for (const auto& f : base_families()) {
    INFO(f.name);
    CHECK(t::disagreements<TestType>(f, /*lifted=*/f.quads.size() <= 5000) == 0);
  }
}

TEMPLATE_TEST_CASE("agrees with the oracle on families scaled by 2^k", "[predicates]", Robust,
                   Exact) {
  for (const auto& f : scalable_families()) {
    for (int k : kScales) {
      const t::Family s = t::scaled_family(f, k);
      INFO(s.name << ": " << s.triples.size() << " triples, " << s.quads.size() << " quads");
      CHECK(t::disagreements<TestType>(s) == 0);
    }
  }
}

TEMPLATE_TEST_CASE("exactly degenerate inputs give exactly zero", "[predicates]", Robust, Exact) {
  // No oracle needed: lattice points on one circle, and points on y = +-x and on isosceles
  // trapezoids, are degenerate by construction.
  for (const auto& f : {t::lattice_cocircular(32045, 3000, 21), t::inexact_degenerate(3000, 40, 22),
                        t::inexact_degenerate(3000, 900, 23)}) {
    INFO(f.name);
    std::size_t nonzero = 0;
    for (const auto& q : f.quads) {
      nonzero += TestType::incircle(q[0], q[1], q[2], q[3]) != 0;
      nonzero += TestType::orient3d_lifted(q[0], q[1], q[2], q[3]) != 0;
    }
    CHECK(nonzero == 0);
  }
  for (const auto& f : {t::inexact_degenerate(3000, 40, 24), t::inexact_degenerate(3000, 1000, 25)}) {
    INFO(f.name);
    std::size_t nonzero = 0;
    for (const auto& q : f.triples) nonzero += TestType::orient2d(q[0], q[1], q[2]) != 0;
    CHECK(nonzero == 0);
  }
}

TEMPLATE_TEST_CASE("extreme single queries", "[predicates]", Robust, Exact) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double big = DBL_MAX;
  using P = circumspect::Point;
  // Collinear through the origin, spanning the whole range.
  CHECK(TestType::orient2d(P{tiny, tiny}, P{big, big}, P{-big, -big}) == 0);
  CHECK(TestType::orient2d(P{0, tiny}, P{big, 0}, P{0, 0}) == -1);
  CHECK(TestType::orient2d(P{big, 0}, P{0, tiny}, P{0, 0}) == 1);
  CHECK(TestType::orient2d(P{-big, -big}, P{big, big}, P{big, big - 0x1p970}) == -1);
  // The circle through three points at the extremes, with d just inside / outside / on it.
  CHECK(TestType::incircle(P{big, 0}, P{0, big}, P{-big, 0}, P{0, 0}) == 1);
  CHECK(TestType::incircle(P{big, 0}, P{0, big}, P{-big, 0}, P{0, -big}) == 0);
  CHECK(TestType::incircle(P{tiny, 0}, P{0, tiny}, P{-tiny, 0}, P{0, -tiny}) == 0);
  CHECK(TestType::incircle(P{tiny, 0}, P{0, tiny}, P{-tiny, 0}, P{0, 0}) == 1);
  CHECK(TestType::incircle(P{tiny, 0}, P{0, tiny}, P{-tiny, 0}, P{big, big}) == -1);
  CHECK(TestType::incircle(P{big, 0}, P{0, big}, P{-big, 0}, P{tiny, tiny}) == 1);
  // All points equal, or all zero.
  CHECK(TestType::orient2d(P{0, 0}, P{0, 0}, P{0, 0}) == 0);
  CHECK(TestType::orient2d(P{1, 3}, P{1, 3}, P{1, 3}) == 0);
  CHECK(TestType::incircle(P{1, 3}, P{1, 3}, P{1, 3}, P{1, 3}) == 0);
  CHECK(TestType::incircle(P{0.1, 0.3}, P{0.1, 0.3}, P{0.7, 0.3}, P{0.1, 0.3}) == 0);
  CHECK(TestType::incircle(P{big, tiny}, P{big, tiny}, P{big, tiny}, P{big, tiny}) == 0);
}
