// Benchmark: the oracle's exact path, integers at a common binary exponent (what it uses) against
// the same incircle determinant in Boost rationals (cpp_rational, exact from each double), on
// quadruples that no filter can decide. It is how the oracle's representation was chosen.
#include <boost/multiprecision/cpp_int.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "oracle/exact.h"

namespace {

using circumspect::Point;
using boost::multiprecision::cpp_rational;
using Clock = std::chrono::steady_clock;

int rational_incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  cpp_rational adx = cpp_rational(a.x) - d.x, ady = cpp_rational(a.y) - d.y;
  cpp_rational bdx = cpp_rational(b.x) - d.x, bdy = cpp_rational(b.y) - d.y;
  cpp_rational cdx = cpp_rational(c.x) - d.x, cdy = cpp_rational(c.y) - d.y;
  cpp_rational det = (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) +
                     (bdx * bdx + bdy * bdy) * (cdx * ady - cdy * adx) +
                     (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
  return det.sign();
}

template <class F>
double ns_per_query(const std::vector<Point>& p, int queries, F&& f, long& sink) {
  auto start = Clock::now();
  for (int i = 0; i < queries; ++i) {
    std::size_t k = (std::size_t(i) * 4) % (p.size() - 3);
    sink += f(p[k], p[k + 1], p[k + 2], p[k + 3]);
  }
  return std::chrono::duration<double, std::nano>(Clock::now() - start).count() / queries;
}

}  // namespace

int main() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  std::vector<Point> circle(4096);
  for (auto& q : circle) {
    double t = angle(rng);
    q = {std::cos(t), std::sin(t)};  // rounded: nearly, not exactly, cocircular
  }
  long sink = 0;
  const int n = 100000;
  double integers = ns_per_query(circle, n, circumspect::oracle::detail::exact_incircle_bigint, sink);
  double rationals = ns_per_query(circle, n, rational_incircle, sink);
  long agree = 0;
  for (std::size_t k = 0; k + 3 < 4000; k += 4)
    agree += circumspect::oracle::detail::exact_incircle_bigint(circle[k], circle[k + 1], circle[k + 2], circle[k + 3]) ==
             rational_incircle(circle[k], circle[k + 1], circle[k + 2], circle[k + 3]);
  std::printf("| exact incircle, rounded circle points | ns per query |\n|---|---:|\n");
  std::printf("| cpp_int at a common binary exponent | %.0f |\n", integers);
  std::printf("| cpp_rational | %.0f |\n", rationals);
  std::printf("rationals / integers: %.1f (signs agreed on %ld of 1000; sink %ld)\n",
              rationals / integers, agree, sink);
  return 0;
}
