// ns per orient2d / incircle for Naive, Robust, Exact, the oracle and CGAL's Epick, on uniform,
// near-cocircular and exactly cocircular inputs. Prints a Markdown table and the two target
// ratios (Robust/Naive on uniform incircle, Robust/CGAL on near-cocircular incircle).
//
// Method: a pool of points per input and pre-generated query index arrays (so every
// implementation answers the same queries in the same order); each cell runs whole passes over
// the queries until it has spent at least kBudget (at most kMaxQueries queries; the oracle gets
// fewer), timed with steady_clock, best of kTrials; results are summed into a volatile sink so
// no call is elided.
// Before timing, every implementation's signs are checked against the oracle on a sample.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "fuzz/generators.h"
#include "oracle/exact.h"
#include "predicates/kernel.h"

namespace {

using circumspect::Point;
namespace pred = circumspect::predicates;
namespace oracle = circumspect::oracle;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using clock_type = std::chrono::steady_clock;

constexpr double kBudget = 0.25;  // seconds per trial, at least
constexpr int kTrials = 3;
constexpr std::size_t kQueries = 1 << 20;
constexpr std::size_t kMaxQueries = 4 << 20;
constexpr std::size_t kOracleQueries = 1 << 15;

struct Input {
  std::string name;
  std::vector<Point> points;
  std::vector<Epick::Point_2> cgal_points;
  std::vector<std::array<uint32_t, 4>> queries;  // orient2d uses the first three
};

Input make_input(std::string name, std::vector<Point> pts, std::mt19937_64& rng) {
  Input in{std::move(name), std::move(pts), {}, {}};
  for (const Point& p : in.points) in.cgal_points.emplace_back(p.x, p.y);
  std::uniform_int_distribution<uint32_t> pick(0, static_cast<uint32_t>(in.points.size() - 1));
  in.queries.resize(kQueries);
  for (auto& q : in.queries) {
    do {  // four distinct points, so cocircular lattice quadruples are truly degenerate
      for (auto& i : q) i = pick(rng);
    } while (q[0] == q[1] || q[0] == q[2] || q[0] == q[3] || q[1] == q[2] || q[1] == q[3] ||
             q[2] == q[3]);
  }
  return in;
}

std::vector<Input> make_inputs() {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0, 1), angle(0, 2 * M_PI);
  std::vector<Point> uniform(4096), circle(4096), lattice;
  for (auto& p : uniform) p = {u(rng), u(rng)};
  for (auto& p : circle) {
    const double t = angle(rng);
    p = {std::cos(t), std::sin(t)};
  }
  lattice = circumspect::fuzz::lattice_circle(32045);
  std::vector<Input> in;
  in.push_back(make_input("uniform [0,1)^2", uniform, rng));
  in.push_back(make_input("near-cocircular", circle, rng));
  in.push_back(make_input("cocircular x^2+y^2=32045^2", lattice, rng));
  return in;
}

// Runs f over the queries in whole passes until kBudget has elapsed (or max_queries are done),
// kTrials times, and returns the least ns per query (the machine may be shared: the minimum is
// the least disturbed trial). f is a lambda, inlined into the loop: the only call left per
// query is the implementation's own.
template <class F>
double time_cell(const Input& in, std::size_t max_queries, F f) {
  volatile long sink = 0;
  double best = 1e300;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::size_t done = 0;
    const auto start = clock_type::now();
    double elapsed = 0;
    do {
      long sum = 0;
      const std::size_t n = std::min(max_queries - done, in.queries.size());
      for (std::size_t i = 0; i < n; ++i) sum += f(in.queries[i]);
      sink = sink + sum;
      done += n;
      elapsed = std::chrono::duration<double>(clock_type::now() - start).count();
    } while (elapsed < kBudget && done < max_queries);
    best = std::min(best, elapsed * 1e9 / static_cast<double>(done));
  }
  return best;
}

constexpr int kImpls = 5;
constexpr const char* kImplNames[kImpls] = {"Naive", "Robust", "Exact", "oracle", "CGAL Epick"};

// ns per query of each implementation, for orient2d (incircle = false) or incircle.
std::array<double, kImpls> measure(const Input& in, bool incircle) {
  const auto& p = in.points;
  const auto& c = in.cgal_points;
  const auto orient = Epick().orientation_2_object();
  const auto side = Epick().side_of_oriented_circle_2_object();
  std::array<double, kImpls> ns{};
  if (incircle) {
    ns[0] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return pred::Naive::incircle(p[q[0]], p[q[1]], p[q[2]], p[q[3]]); });
    ns[1] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return pred::Robust::incircle(p[q[0]], p[q[1]], p[q[2]], p[q[3]]); });
    ns[2] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return pred::Exact::incircle(p[q[0]], p[q[1]], p[q[2]], p[q[3]]); });
    ns[3] = time_cell(in, kOracleQueries, [&](const auto& q) {
      return oracle::incircle(p[q[0]], p[q[1]], p[q[2]], p[q[3]]); });
    ns[4] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return static_cast<int>(side(c[q[0]], c[q[1]], c[q[2]], c[q[3]])); });
  } else {
    ns[0] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return pred::Naive::orient2d(p[q[0]], p[q[1]], p[q[2]]); });
    ns[1] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return pred::Robust::orient2d(p[q[0]], p[q[1]], p[q[2]]); });
    ns[2] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return pred::Exact::orient2d(p[q[0]], p[q[1]], p[q[2]]); });
    ns[3] = time_cell(in, kOracleQueries, [&](const auto& q) {
      return oracle::orient2d(p[q[0]], p[q[1]], p[q[2]]); });
    ns[4] = time_cell(in, kMaxQueries, [&](const auto& q) {
      return static_cast<int>(orient(c[q[0]], c[q[1]], c[q[2]])); });
  }
  return ns;
}

// Disagreements with the oracle on the first n queries: {Naive, Robust, Exact, CGAL}.
// CGAL's ON_POSITIVE_SIDE (+1) is "inside the circle of counter-clockwise p, q, r", and
// LEFT_TURN (+1) is counter-clockwise: both match kernel.h's signs.
std::array<std::size_t, 4> disagreements(const Input& in, std::size_t n) {
  const auto& p = in.points;
  const auto& c = in.cgal_points;
  const auto orient = Epick().orientation_2_object();
  const auto side = Epick().side_of_oriented_circle_2_object();
  std::array<std::size_t, 4> bad{};
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = in.queries[i];
    const Point &a = p[q[0]], &b = p[q[1]], &cc = p[q[2]], &d = p[q[3]];
    const int o = oracle::orient2d(a, b, cc), ic = oracle::incircle(a, b, cc, d);
    bad[0] += (pred::Naive::orient2d(a, b, cc) != o) + (pred::Naive::incircle(a, b, cc, d) != ic);
    bad[1] += (pred::Robust::orient2d(a, b, cc) != o) + (pred::Robust::incircle(a, b, cc, d) != ic);
    bad[2] += (pred::Exact::orient2d(a, b, cc) != o) + (pred::Exact::incircle(a, b, cc, d) != ic);
    bad[3] += (static_cast<int>(orient(c[q[0]], c[q[1]], c[q[2]])) != o) +
              (static_cast<int>(side(c[q[0]], c[q[1]], c[q[2]], c[q[3]])) != ic);
  }
  return bad;
}

// The share of Robust's answers each tier gave, over one pass.
std::string tier_mix(const Input& in, bool incircle) {
  const auto& p = in.points;
  pred::tier_counts() = pred::TierCounts{};
  for (const auto& q : in.queries) {
    if (incircle) (void)pred::Robust::incircle(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
    else (void)pred::Robust::orient2d(p[q[0]], p[q[1]], p[q[2]]);
  }
  const auto t = pred::tier_counts();
  const double n = static_cast<double>(t.filter + t.expansion + t.bigint) / 100.0;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.1f%% / %.1f%% / %.1f%%", t.filter / n, t.expansion / n,
                t.bigint / n);
  return buf;
}

}  // namespace

int main() {
  const auto inputs = make_inputs();
  for (const auto& in : inputs) {
    const auto bad = disagreements(in, 20000);
    std::printf("check %-28s disagreements with the oracle in 2x20000 signs: Naive %zu, "
                "Robust %zu, Exact %zu, CGAL %zu\n",
                in.name.c_str(), bad[0], bad[1], bad[2], bad[3]);
  }
  std::printf("\n| predicate | input | Robust tiers (filter / expansion / bigint) |");
  for (const char* n : kImplNames) std::printf(" %s |", n);
  std::printf("\n|---|---|---|");
  for (int i = 0; i < kImpls; ++i) std::printf("---:|");
  std::printf("\n");
  double uniform_incircle_ratio = 0, near_incircle_ratio = 0;
  for (bool incircle : {false, true}) {
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const auto ns = measure(inputs[k], incircle);
      std::printf("| %s | %s | %s |", incircle ? "incircle" : "orient2d", inputs[k].name.c_str(),
                  tier_mix(inputs[k], incircle).c_str());
      for (double v : ns) std::printf(" %.1f |", v);
      std::printf("\n");
      if (incircle && k == 0) uniform_incircle_ratio = ns[1] / ns[0];
      if (incircle && k == 1) near_incircle_ratio = ns[1] / ns[4];
    }
  }
  std::printf("\n(ns per query; Release build, one thread.)\n");
  std::printf("Robust / Naive, uniform incircle:         %.2f  (target <= 1.5)\n",
              uniform_incircle_ratio);
  std::printf("Robust / CGAL Epick, near-cocircular incircle: %.2f  (target <= 2)\n",
              near_incircle_ratio);
  return 0;
}
