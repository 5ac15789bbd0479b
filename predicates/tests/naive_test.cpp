// Naive: right wherever its certificate says so (which tests the filter's error bound, the same
// one Robust trusts), and demonstrably wrong on Kettner's grid (that is what it is for).
#include <catch2/catch.hpp>

#include "predicates/kernel.h"
#include "predicates/tests/check.h"

using circumspect::predicates::Naive;
using circumspect::predicates::naive_incircle_certified;
using circumspect::predicates::naive_orient2d_certified;
namespace oracle = circumspect::oracle;
namespace t = circumspect::test;

namespace {

struct CertifiedTally {
  std::size_t queries = 0, certified = 0, certified_wrong = 0, wrong = 0;
};

CertifiedTally tally(const t::Family& f) {
  CertifiedTally c;
  for (const auto& [a, b, d] : f.triples) {
    const auto r = naive_orient2d_certified(a, b, d);
    const int want = oracle::orient2d(a, b, d);
    ++c.queries;
    c.certified += r.certified;
    c.certified_wrong += r.certified && r.sign != want;
    c.wrong += r.sign != want;
    if (r.sign != Naive::orient2d(a, b, d)) FAIL_CHECK("certified sign differs from Naive's");
  }
  for (const auto& [a, b, cc, d] : f.quads) {
    const auto r = naive_incircle_certified(a, b, cc, d);
    const int want = oracle::incircle(a, b, cc, d);
    ++c.queries;
    c.certified += r.certified;
    c.certified_wrong += r.certified && r.sign != want;
    c.wrong += r.sign != want;
    if (r.sign != Naive::incircle(a, b, cc, d)) FAIL_CHECK("certified sign differs from Naive's");
  }
  return c;
}

}  // namespace

TEST_CASE("Naive agrees with the oracle wherever it is certified", "[predicates][naive]") {
  const t::Family families[] = {
      t::uniform(20000, 41),          t::kettner_orient(),
      t::kettner_incircle(),          t::lattice_cocircular(32045, 2000, 42),
      t::rounded_circle(20000, 43),   t::extreme_mix(20000, 44),
      t::offset_2_40(5000, 45),       t::inexact_degenerate(5000, 30, 46),
      t::random_bits(20000, 47),      t::rounded_curves(50000, 52),      t::scaled_family(t::uniform(5000, 48), -1000),
      t::scaled_family(t::uniform(5000, 49), 700), t::scaled_family(t::rounded_circle(5000, 50), -880)};
  for (const auto& f : families) {
    const auto c = tally(f);
    INFO(f.name << ": " << c.certified << " of " << c.queries << " certified");
    CHECK(c.certified_wrong == 0);
  }
  // The filter is worth having: it certifies almost every easy query.
  const auto easy = tally(t::uniform(20000, 51));
  CHECK(easy.certified > easy.queries * 99 / 100);
}

TEST_CASE("Naive is wrong on Kettner's near-collinear grid", "[predicates][naive]") {
  const auto grid = t::kettner_orient();
  std::size_t wrong = 0;
  for (const auto& [p, q, r] : grid.triples) wrong += Naive::orient2d(p, q, r) != oracle::orient2d(p, q, r);
  INFO(wrong << " wrong signs of " << grid.triples.size());
  CHECK(wrong > 1000);
  // The classic failure itself: on the first grid (line y = x through (12,12), (24,24)) the
  // double evaluation puts points strictly on the wrong side of the line.
  const circumspect::Point q{12, 12}, r{24, 24};
  bool witnessed = false;
  for (int i = 0; i < 256 && !witnessed; ++i) {
    for (int j = 0; j < 256 && !witnessed; ++j) {
      const circumspect::Point p{t::ulp_step(0.5, i), t::ulp_step(0.5, j)};
      const int naive = Naive::orient2d(p, q, r), exact = oracle::orient2d(p, q, r);
      witnessed = naive != 0 && naive == -exact;
    }
  }
  CHECK(witnessed);
}

TEST_CASE("Naive is wrong on near-cocircular grids", "[predicates][naive]") {
  const auto grid = t::kettner_incircle();
  std::size_t wrong = 0;
  for (const auto& [a, b, c, d] : grid.quads) {
    wrong += Naive::incircle(a, b, c, d) != oracle::incircle(a, b, c, d);
  }
  INFO(wrong << " wrong signs of " << grid.quads.size());
  CHECK(wrong > 0);
}
