// Stage 2: exact signs by floating-point expansions, adaptively (after Shewchuk 1997, §4-5).
//
// Precondition (checked by exact.cpp): every nonzero coordinate lies in the predicate's exponent
// window (detail/exact_eval.h), so no operation here overflows or underflows, every TwoSum and
// TwoProduct is exact, and the error bounds below hold as proved.
//
// x denotes the rounded coordinate differences, X the exact ones (X = x + tail, |tail| <= u|x|).
// Each predicate runs these steps, stopping at the first that decides:
//   B  D(x), accurately (orient2d: exactly, as a 4-component expansion; incircle: in
//      double-double with a proven error), decides when it clears a bound on |D(X) - D(x)|;
//   -  if every tail is zero, X = x and the exact sign of D(x) is the answer (incircle: from
//      the double-double value if its error allows, else 128-bit integers, else expansions);
//   C  Shewchuk's first-order correction for the tails, with his bound on the remainder;
//   D  D(X) exactly, by expansion arithmetic on the two-component differences.
// B and C are floating-point filters with proven bounds; D is exact unconditionally. On
// near-degenerate input almost everything ends at C; D is reached by exact degeneracies whose
// differences are inexact.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "predicates/detail/exact_eval.h"
#include "predicates/detail/expansion.h"

namespace circumspect::predicates::detail {
namespace {

constexpr double u = 0x1p-53;
// Shewchuk's coefficients (1997, section 4.3 for orient2d, 4.4 for incircle).
constexpr double kResultErr = (3.0 + 8.0 * u) * u;
constexpr double kCcwErrB = (2.0 + 12.0 * u) * u;
constexpr double kCcwErrC = (9.0 + 64.0 * u) * u * u;
constexpr double kIccErrC = (44.0 + 576.0 * u) * u * u;
// Ours (derived at incircle_rounded and incircle_expansion below, with margin): the
// double-double error of D(x), and step B's bound on what the differences' roundoff changes.
constexpr double kDoubleDouble = 128.0 * u * u;
constexpr double kIccB = (4.0 + 256.0 * u) * u;

int sign(double v) { return (v > 0) - (v < 0); }

// p - q exactly, as an expansion in increasing magnitude: {roundoff, rounded difference}
// (nonadjacent), or just {rounded difference} when the roundoff is zero.
struct Diff {
  double e[2];
  int n;
};
Diff exact_diff(double p, double q) {
  const double x = p - q;
  const double t = two_diff_tail(p, q, x);
  if (t == 0) return {{x, 0}, 1};
  return {{t, x}, 2};
}
Diff rounded_diff(double x) { return {{x, 0}, 1}; }

// h = x · y exactly: at most 8 components, strongly nonoverlapping.
int product(const Diff& x, const Diff& y, double* h) {
  if (y.n == 1) return scale_expansion(x.n, x.e, y.e[0], h);
  double p[4], q[4];
  const int n = scale_expansion(x.n, x.e, y.e[1], p);
  const int m = scale_expansion(x.n, x.e, y.e[0], q);
  return expansion_sum(n, p, m, q, h);
}

// h = x·y - z·w exactly, compressed (so nonadjacent, as multiply_expansions needs): <= 16.
int product_difference(const Diff& x, const Diff& y, const Diff& z, const Diff& w, double* h) {
  double l[8], r[8];
  const int nl = product(x, y, l);
  const int nr = product(z, w, r);
  expansion_negate(nr, r);
  return compress(expansion_sum(nl, l, nr, r, h), h, h);
}

// Step D of orient2d.
int orient2d_exact(const Point& a, const Point& b, const Point& c) {
  double det[16];
  const int n = product_difference(exact_diff(a.x, c.x), exact_diff(b.y, c.y),
                                   exact_diff(a.y, c.y), exact_diff(b.x, c.x), det);
  return expansion_sign(n, det);
}

// One term (px^2 + py^2)·(qx·ry - qy·rx) of incircle, exactly, compressed: <= 512 components.
int incircle_term(const Diff& px, const Diff& py, const Diff& qx, const Diff& qy, const Diff& rx,
                  const Diff& ry, double* h) {
  double minor[16], lift[16], t1[8], t2[8], scratch[512 + 32];
  const int nm = product_difference(qx, ry, qy, rx, minor);
  const int n1 = product(px, px, t1);
  const int n2 = product(py, py, t2);
  const int nl = compress(expansion_sum(n1, t1, n2, t2, lift), lift, lift);
  return compress(multiply_expansions(nm, minor, nl, lift, h, scratch), h, h);
}

// The incircle determinant of the differences dx[i], dy[i] (rows a, b, c relative to d),
// exactly, compressed, into det (<= 1536 components; far fewer when the differences have one
// component each). Returns its length.
int incircle_determinant(const Diff dx[3], const Diff dy[3], double* det) {
  double t[3][512], ab[1024];
  int n[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    n[i] = incircle_term(dx[i], dy[i], dx[j], dy[j], dx[k], dy[k], t[i]);
  }
  const int nab = expansion_sum(n[0], t[0], n[1], t[1], ab);
  return compress(expansion_sum(nab, ab, n[2], t[2], det), det, det);
}

// Step D of incircle.
int incircle_exact(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Diff dx[3] = {exact_diff(a.x, d.x), exact_diff(b.x, d.x), exact_diff(c.x, d.x)};
  const Diff dy[3] = {exact_diff(a.y, d.y), exact_diff(b.y, d.y), exact_diff(c.y, d.y)};
  double det[1536];
  return expansion_sign(incircle_determinant(dx, dy, det), det);
}

}  // namespace

int orient2d_expansion(const Point& a, const Point& b, const Point& c) {
  const double acx = a.x - c.x, bcx = b.x - c.x;
  const double acy = a.y - c.y, bcy = b.y - c.y;
  double left, left_tail, right, right_tail, fin[4];
  two_product(acx, bcy, left, left_tail);
  two_product(acy, bcx, right, right_tail);
  two_two_diff(left, left_tail, right, right_tail, fin);
  // Step B.
  const double detsum = std::fabs(left) + std::fabs(right);
  double det = expansion_estimate(4, fin);
  if (std::fabs(det) > kCcwErrB * detsum) return sign(det);
  const double acxt = two_diff_tail(a.x, c.x, acx), bcxt = two_diff_tail(b.x, c.x, bcx);
  const double acyt = two_diff_tail(a.y, c.y, acy), bcyt = two_diff_tail(b.y, c.y, bcy);
  if (acxt == 0 && acyt == 0 && bcxt == 0 && bcyt == 0) return expansion_sign(4, fin);
  // Step C.
  const double bound = kCcwErrC * detsum + kResultErr * std::fabs(det);
  det += (acx * bcyt + bcy * acxt) - (acy * bcxt + bcx * acyt);
  if (std::fabs(det) > bound) return sign(det);
  return orient2d_exact(a, b, c);
}

namespace {

// Step C's first-order correction of incircle for the difference tails (Shewchuk's formula).
double incircle_tail_correction(const double dx[3], const double dy[3], const double tx[3],
                                const double ty[3]) {
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double lift = dx[i] * dx[i] + dy[i] * dy[i];
    const double minor = dx[j] * dy[k] - dy[j] * dx[k];
    const double minor_tail = (dx[j] * ty[k] + dy[k] * tx[j]) - (dy[j] * tx[k] + dx[k] * ty[j]);
    sum += lift * minor_tail + 2.0 * (dx[i] * tx[i] + dy[i] * ty[i]) * minor;
  }
  return sum;
}

// Step B of incircle: D(x), the determinant of the rounded differences x, in double-double
// arithmetic, with Shewchuk's permanent. Per term i (j, k the next rows), with every TwoSum and
// TwoProduct exact:
//   lift  = x_i^2 + y_i^2 = P + sP exactly, P = fl(fl(x_i^2) + fl(y_i^2)), |sP| <= (2u+u^2)P;
//   minor = x_j·y_k - y_j·x_k = R + sR exactly, R = fl(Q1 - Q2), N = |Q1| + |Q2|,
//           Q1 = fl(x_j·y_k), Q2 = fl(y_j·x_k), |sR| <= (2u+u^2)N;
//   lift·minor = P·R + P·sR + sP·R + sP·sR, where P·R = H + h exactly (TwoProduct), and P·sR,
//   sP·R are rounded from the computed sR, sP (each within 6u^2·P·N) and sP·sR (<= 4u^2·P·N)
//   is dropped: 16u^2·P·N per term. The three H are summed by TwoSums (exact), the 11 small
//   values (at most 7u·Pi in total, Pi = sum P·N) in plain doubles: gamma_10 · 7u·Pi = 70u^2·Pi.
//   So |det - D(x)| <= 86u^2·Pi + u·|det| (the last for the final rounding), and with
//   Pi <= permanent·(1 + 3u), kDoubleDouble = 128u^2 below bounds the absolute part.
struct RoundedDeterminant {
  double det, permanent;
};
RoundedDeterminant incircle_rounded(const double dx[3], const double dy[3]) {
  double big[3], small = 0, permanent = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    double xx, xxt, yy, yyt, p, pt, q1, q1t, q2, q2t, r, rt, h;
    two_product(dx[i], dx[i], xx, xxt);
    two_product(dy[i], dy[i], yy, yyt);
    two_sum(xx, yy, p, pt);
    const double sp = (pt + xxt) + yyt;
    two_product(dx[j], dy[k], q1, q1t);
    two_product(dy[j], dx[k], q2, q2t);
    two_sum(q1, -q2, r, rt);
    const double sr = (rt + q1t) - q2t;
    two_product(p, r, big[i], h);
    small += h;
    small += p * sr;
    small += sp * r;
    permanent += (std::fabs(q1) + std::fabs(q2)) * p;
  }
  double s1, e1, s, e2;
  two_sum(big[0], big[1], s1, e1);
  two_sum(s1, big[2], s, e2);
  small += e1;
  small += e2;
  return {s + small, permanent};
}

// D(x) in 128-bit integers when the differences are small integer multiples of one power of two
// (integer and lattice inputs, the commonest exactly degenerate ones): with every |x / 2^g| <
// 2^28, lifts and minors are below 2^57, terms below 2^114 and D below 2^116. Scaling by 2^-g is
// exact here (in the window every nonzero difference is a multiple of 2^-222, and 2^-g >=
// 2^-226, far from underflow). Returns false when the differences are not of that form.
bool small_integer_incircle(const double dx[3], const double dy[3], int& result) {
  double m = 0;
  for (int i = 0; i < 3; ++i) m = std::max(m, std::max(std::fabs(dx[i]), std::fabs(dy[i])));
  if (m == 0) {  // all four points coincide
    result = 0;
    return true;
  }
  const double scale = std::ldexp(1.0, 27 - std::ilogb(m));  // m·scale < 2^28
  __int128 x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    const double sx = dx[i] * scale, sy = dy[i] * scale;
    const auto ix = static_cast<int64_t>(sx), iy = static_cast<int64_t>(sy);
    if (static_cast<double>(ix) != sx || static_cast<double>(iy) != sy) return false;
    x[i] = ix;
    y[i] = iy;
  }
  __int128 det = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    det += (x[i] * x[i] + y[i] * y[i]) * (x[j] * y[k] - y[j] * x[k]);
  }
  result = (det > 0) - (det < 0);
  return true;
}

// The exact sign of D(x) when every difference was exact (all tails zero): from the
// double-double value when its error bound allows, else from 128-bit integers, else from the
// exact expansion.
int incircle_rounded_sign(const double dx[3], const double dy[3], const RoundedDeterminant& r) {
  if (std::fabs(r.det) > kDoubleDouble * r.permanent + kResultErr * std::fabs(r.det)) {
    return sign(r.det);
  }
  int s = 0;
  if (small_integer_incircle(dx, dy, s)) return s;
  const Diff rx[3] = {rounded_diff(dx[0]), rounded_diff(dx[1]), rounded_diff(dx[2])};
  const Diff ry[3] = {rounded_diff(dy[0]), rounded_diff(dy[1]), rounded_diff(dy[2])};
  double fin[1536];
  return expansion_sign(incircle_determinant(rx, ry, fin), fin);
}

}  // namespace

int incircle_expansion(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double dx[3] = {a.x - d.x, b.x - d.x, c.x - d.x};
  const double dy[3] = {a.y - d.y, b.y - d.y, c.y - d.y};
  const RoundedDeterminant r = incircle_rounded(dx, dy);
  // Step B. |D(X) - D(x)| <= ((1+u)^4 - 1)·sum|monomials of x| <= (4u + 40u^2)·permanent (the
  // differences' roundoff is at most u relative each; permanent is that sum after at most 7
  // roundings), plus the double-double error above.
  if (std::fabs(r.det) > kIccB * r.permanent + kResultErr * std::fabs(r.det)) return sign(r.det);
  const Point* p[3] = {&a, &b, &c};
  double tx[3], ty[3];
  for (int i = 0; i < 3; ++i) {
    tx[i] = two_diff_tail(p[i]->x, d.x, dx[i]);
    ty[i] = two_diff_tail(p[i]->y, d.y, dy[i]);
  }
  if (tx[0] == 0 && tx[1] == 0 && tx[2] == 0 && ty[0] == 0 && ty[1] == 0 && ty[2] == 0) {
    return incircle_rounded_sign(dx, dy, r);
  }
  // Step C: Shewchuk's first-order correction and bound, widened by the double-double error
  // (absolute kDoubleDouble·permanent and relative 2u·|det|; his bound assumes det is the
  // estimate of an exact expansion of D(x)).
  const double bound = (kIccErrC + kDoubleDouble) * r.permanent +
                       (kResultErr + 2 * u) * std::fabs(r.det);
  const double det = r.det + incircle_tail_correction(dx, dy, tx, ty);
  if (std::fabs(det) > bound) return sign(det);
  return incircle_exact(a, b, c, d);
}

}  // namespace circumspect::predicates::detail
