#include "oracle/angle_bound.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "oracle/dyadic.h"

namespace circumspect::oracle {
namespace {

using detail::cpp_int;

// Working precision: every fixed-point value below is an integer V standing for V · 2^-P.
constexpr unsigned P = 384;

cpp_int one() { return cpp_int(1) << P; }

cpp_int floor_div(const cpp_int& n, const cpp_int& d) {  // d > 0
  cpp_int q = n / d;                                     // truncates toward zero
  if (n.sign() < 0 && q * d != n) q -= 1;
  return q;
}
cpp_int ceil_div(const cpp_int& n, const cpp_int& d) { return -floor_div(-n, d); }

// A fixed-point value with an error bound: the true value lies in [v - err, v + err].
struct Approx {
  cpp_int v;
  cpp_int err;
};

// atan(1/k) · 2^P. power_n = floor(2^P / k^(2n+1)) exactly (nested floors of positive integer
// divisions compose), term_n = floor(power_n / (2n+1)) is the exact term floored: error < 1
// unit each. The series alternates with decreasing terms, so the tail after the last nonzero
// term is below one unit. Total error < terms + 1 units.
Approx atan_inverse(unsigned k) {
  cpp_int power = one() / k, sum = 0;
  unsigned n = 0;
  for (; power != 0; ++n) {
    cpp_int term = power / (2 * n + 1);
    sum += (n % 2 == 0) ? term : cpp_int(-term);
    power /= k * k;
  }
  return {sum, cpp_int(n + 2)};
}

Approx pi() {  // Machin: π = 16 atan(1/5) − 4 atan(1/239)
  Approx a = atan_inverse(5), b = atan_inverse(239);
  return {16 * a.v - 4 * b.v, 16 * a.err + 4 * b.err};
}

// Taylor series of sin (odd = true, t0 = y) or cos (t0 = 1) at the exact point y = Y·2^-P,
// 0 < y < 1.6. t_{n+1} = t_n · y² / q_n with q_n >= 2; each step floors twice and inherits a
// contracted error from t_n, so every computed term is within 8 units of its true value
// (a loose bound: the recurrence e' <= 0.6 e + 2.3 has fixed point below 6). Stopping when the
// computed term is 0 leaves a tail below 8 units. Error bound: 8 · (terms + 2) units.
Approx taylor(const cpp_int& y, bool odd) {
  cpp_int y2 = (y * y) >> P;
  cpp_int term = odd ? y : one(), sum = 0;
  unsigned n = 0;
  for (; term != 0; ++n) {
    sum += (n % 2 == 0) ? term : cpp_int(-term);
    unsigned q = odd ? (2 * n + 2) * (2 * n + 3) : (2 * n + 1) * (2 * n + 2);
    term = ((term * y2) >> P) / q;
  }
  return {sum, cpp_int(8 * (n + 2))};
}

struct Interval {
  cpp_int lo, hi;
};

// tan(x°) for x = M · 2^e degrees, 0 < x < 90, as a certified fixed-point interval.
Interval tan_degrees(const cpp_int& M, int e) {
  Approx p = pi();
  // X = x · π / 180 in fixed point, enclosing the error of π.
  cpp_int num_lo = M * (p.v - p.err), num_hi = M * (p.v + p.err), den = 180;
  if (e >= 0) {
    num_lo <<= e;
    num_hi <<= e;
  } else {
    den <<= -e;
  }
  cpp_int x_lo = floor_div(num_lo, den), x_hi = ceil_div(num_hi, den);
  // sin increases and cos decreases on (0, π/2), so the extremes sit at the interval's ends.
  Approx s_lo = taylor(x_lo, true), s_hi = taylor(x_hi, true);
  Approx c_lo = taylor(x_hi, false), c_hi = taylor(x_lo, false);
  cpp_int sin_lo = s_lo.v - s_lo.err, sin_hi = s_hi.v + s_hi.err;
  cpp_int cos_lo = c_lo.v - c_lo.err, cos_hi = c_hi.v + c_hi.err;
  if (cos_lo.sign() <= 0 || sin_lo.sign() <= 0)
    throw std::invalid_argument("angle bound too close to 0 or 90 degrees to certify");
  return {floor_div(sin_lo << P, cos_hi) - 1, ceil_div(sin_hi << P, cos_lo) + 1};
}

}  // namespace

AngleBound::AngleBound(double degrees) : degrees_(degrees) {
  if (!std::isfinite(degrees) || degrees <= 0 || degrees >= 180)
    throw std::invalid_argument("angle bound must lie strictly between 0 and 180 degrees, got " +
                                std::to_string(degrees));
  if (degrees == 90) {
    right_ = true;
    return;
  }
  obtuse_ = degrees > 90;
  if (degrees == 45 || degrees == 135) {
    exact_ = true;
    tan_lo_ = tan_hi_ = one();
    return;
  }
  // The angle whose tangent is needed, exactly: θ, or 180 − θ for an obtuse bound.
  detail::Dyadic d = detail::decompose(degrees);
  cpp_int M = d.mantissa;
  int e = d.exponent;
  if (obtuse_) {
    if (e >= 0) {
      M = cpp_int(180) - (M << e);
      e = 0;
    } else {
      M = (cpp_int(180) << -e) - M;
    }
  }
  Interval t = tan_degrees(M, e);
  tan_lo_ = t.lo;
  tan_hi_ = t.hi;
}

AngleBound::Order AngleBound::compare(const Point& apex, const Point& b, const Point& c) const {
  auto v = detail::to_common_integers<6>({apex.x, apex.y, b.x, b.y, c.x, c.y});
  cpp_int ux = v[2] - v[0], uy = v[3] - v[1], vx = v[4] - v[0], vy = v[5] - v[1];
  if ((ux.is_zero() && uy.is_zero()) || (vx.is_zero() && vy.is_zero())) return Order::below;
  cpp_int cross = abs(ux * vy - uy * vx);  // |u||v| sin φ >= 0
  cpp_int dot = ux * vx + uy * vy;         // |u||v| cos φ
  if (right_) {
    int s = dot.sign();
    return s < 0 ? Order::above : (s == 0 ? Order::equal : Order::below);
  }
  if (!obtuse_) {
    if (dot.sign() <= 0) return Order::above;  // φ >= 90° > θ
    // φ = atan(cross/dot): φ > θ ⟺ cross > tan θ · dot.
    cpp_int lhs = cross << P;
    cpp_int lo = tan_lo_ * dot, hi = tan_hi_ * dot;
    if (exact_) return lhs > hi ? Order::above : (lhs == hi ? Order::equal : Order::below);
    if (lhs > hi) return Order::above;
    if (lhs < lo) return Order::below;
    return Order::undecided;
  }
  if (dot.sign() >= 0) return Order::below;  // φ <= 90° < θ
  // φ = 180° − atan(cross/−dot): φ > θ ⟺ cross < tan(180° − θ) · (−dot).
  cpp_int lhs = cross << P;
  cpp_int lo = tan_lo_ * -dot, hi = tan_hi_ * -dot;
  if (exact_) return lhs < lo ? Order::above : (lhs == lo ? Order::equal : Order::below);
  if (lhs < lo) return Order::above;
  if (lhs > hi) return Order::below;
  return Order::undecided;
}

}  // namespace circumspect::oracle
