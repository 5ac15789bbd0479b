// Kernel names, the runtime-to-template dispatch, and which tier decides.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <thread>

#include "predicates/kernel.h"
#include "predicates/tests/families.h"

namespace p = circumspect::predicates;
namespace t = circumspect::test;

TEST_CASE("kernel names round-trip", "[predicates]") {
  for (auto id : {p::KernelId::naive, p::KernelId::robust, p::KernelId::exact}) {
    CHECK(p::parse_kernel(p::kernel_name(id)) == id);
    CHECK(p::with_kernel(id, [](auto k) { return decltype(k)::name; }) == p::kernel_name(id));
  }
  CHECK_THROWS_AS(p::parse_kernel("fast"), std::invalid_argument);
  CHECK_THROWS_WITH(p::parse_kernel(""), Catch::Contains("naive") && Catch::Contains("exact"));
}

namespace {

template <class K>
p::TierCounts run(const t::Family& f) {
  p::tier_counts() = p::TierCounts{};
  for (const auto& [a, b, c] : f.triples) (void)K::orient2d(a, b, c);
  for (const auto& [a, b, c, d] : f.quads) (void)K::incircle(a, b, c, d);
  return p::tier_counts();
}

}  // namespace

TEST_CASE("each tier fires on the inputs designed for it", "[predicates][tiers]") {
  SECTION("the filter decides uniform random queries") {
    const auto f = t::uniform(10000, 61);
    const auto c = run<p::Robust>(f);
    CHECK(c.filter + c.expansion + c.bigint == 20000);
    CHECK(c.filter > 19800);
    CHECK(c.bigint == 0);
  }
  SECTION("expansions decide near-degenerate queries") {
    const auto c = run<p::Robust>(t::kettner_incircle());
    CHECK(c.expansion > 10000);
    CHECK(c.bigint == 0);
    const auto d = run<p::Robust>(t::inexact_degenerate(2000, 30, 62));
    CHECK(d.expansion == 4000);
  }
  SECTION("integers decide queries that mix extreme magnitudes") {
    const double tiny = std::numeric_limits<double>::denorm_min();
    t::Family f{"extremes", {{{{tiny, 0}, {DBL_MAX, 0}, {0, tiny}}}},
                {{{{tiny, 0}, {0, DBL_MAX}, {-tiny, 0}, {0, tiny}}}}};
    const auto c = run<p::Robust>(f);
    CHECK(c.bigint == 2);
    CHECK(c.filter == 0);
  }
  SECTION("Exact never uses the filter; Naive counts nothing") {
    const auto c = run<p::Exact>(t::uniform(1000, 63));
    CHECK(c.filter == 0);
    CHECK(c.expansion == 2000);
    const auto n = run<p::Naive>(t::uniform(1000, 64));
    CHECK(n.filter + n.expansion + n.bigint == 0);
  }
  SECTION("counters are per thread") {
    p::tier_counts() = p::TierCounts{};
    (void)p::Robust::orient2d({0, 0}, {1, 0}, {0, 1});
    uint64_t other_thread = 0;
    std::thread worker([&] {
      for (int i = 0; i < 10; ++i) (void)p::Robust::orient2d({0, 0}, {1, 0}, {0, 1});
      other_thread = p::tier_counts().filter;
    });
    worker.join();
    CHECK(other_thread == 10);
    CHECK(p::tier_counts().filter == 1);
  }
}
