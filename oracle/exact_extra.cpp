#include "oracle/exact_extra.h"

#include <algorithm>
#include <stdexcept>

#include "oracle/dyadic.h"
#include "oracle/exact.h"

namespace circumspect::oracle {

using detail::cpp_int;

int dot_sign(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto v = detail::to_common_integers<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  cpp_int dot = (v[2] - v[0]) * (v[6] - v[4]) + (v[3] - v[1]) * (v[7] - v[5]);
  return dot.sign();
}

int compare_twice_area(const Point& a, const Point& b, const Point& c, double area) {
  int e0 = 0;
  auto v = detail::to_common_integers<6>({a.x, a.y, b.x, b.y, c.x, c.y}, &e0);
  // det_real = det_int · 2^(2·e0); 2·area = m · 2^(ea + 1).
  cpp_int det = (v[2] - v[0]) * (v[5] - v[1]) - (v[3] - v[1]) * (v[4] - v[0]);
  detail::Dyadic d = detail::decompose(area);
  cpp_int bound = d.mantissa;
  int shift = (d.exponent + 1) - 2 * e0;  // compare det_int with m · 2^shift
  if (d.mantissa == 0) return det.sign();
  if (shift >= 0) {
    bound <<= shift;
  } else {
    det <<= -shift;
  }
  return det.compare(bound) > 0 ? 1 : (det.compare(bound) < 0 ? -1 : 0);
}

namespace {

// For r collinear with p, q: whether r lies in the closed bounding box of [p, q] (then on it).
bool within_box(const Point& p, const Point& q, const Point& r) {
  return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) &&  //
         std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
}

}  // namespace

bool segments_intersect(const Point& p, const Point& q, const Point& r, const Point& s) {
  int o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
  int o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  // Otherwise they meet only if an endpoint of one lies on the other.
  if (o1 == 0 && within_box(p, q, r)) return true;
  if (o2 == 0 && within_box(p, q, s)) return true;
  if (o3 == 0 && within_box(r, s, p)) return true;
  if (o4 == 0 && within_box(r, s, q)) return true;
  return false;
}

int compare_distances(const Point& p, const Point& a, const Point& b) {
  auto v = detail::to_common_integers<6>({p.x, p.y, a.x, a.y, b.x, b.y});
  cpp_int ax = v[2] - v[0], ay = v[3] - v[1], bx = v[4] - v[0], by = v[5] - v[1];
  cpp_int diff = ax * ax + ay * ay - (bx * bx + by * by);
  return diff.sign();
}

int compare_twice_distance(const Point& a, const Point& p, const Point& q) {
  auto v = detail::to_common_integers<6>({a.x, a.y, p.x, p.y, q.x, q.y});
  cpp_int px = v[2] - v[0], py = v[3] - v[1], qx = v[4] - v[0], qy = v[5] - v[1];
  cpp_int diff = px * px + py * py - 4 * (qx * qx + qy * qy);
  return diff.sign();
}

namespace {

cpp_int cross(const cpp_int& ax, const cpp_int& ay, const cpp_int& bx, const cpp_int& by) {
  return ax * by - ay * bx;
}

// within_tolerance with M taken over the first `scale_from` of the six coordinates' integers
// (0: all of them; 4: p's alone).
bool within_scaled_tolerance(const Point& a, const Point& b, const Point& p,
                             std::size_t scale_from) {
  int e0 = 0;
  auto v = detail::to_common_integers<6>({a.x, a.y, b.x, b.y, p.x, p.y}, &e0);
  // Lengths in units of 2^e0. T / 2^e0 = M·2^-40 + 2^(-1060 - e0) is fractional in general, so
  // T is taken in units of 2^(e0 - k), k = max(40, 1060 + e0): both terms are then integers, and
  // every squared length in units of 2^(2·e0) is compared after multiplying by 2^(2k).
  cpp_int m = 0;
  for (std::size_t i = scale_from; i < v.size(); ++i) m = std::max(m, cpp_int(abs(v[i])));
  const int k = std::max(40, 1060 + e0);
  const cpp_int t = (m << (k - 40)) + (cpp_int(1) << (k - 1060 - e0));
  const cpp_int t2 = t * t;
  const cpp_int dx = v[2] - v[0], dy = v[3] - v[1], wx = v[4] - v[0], wy = v[5] - v[1];
  auto within = [&](const cpp_int& squared) { return (squared << (2 * k)) <= t2; };
  const cpp_int dd = dx * dx + dy * dy, dot = wx * dx + wy * dy;
  // The nearest point of [a, b] is a (dot <= 0), b (dot >= |d|²) or the foot of the
  // perpendicular, at squared distance cross(d, w)² / |d|².
  if (dd == 0 || dot <= 0) return within(wx * wx + wy * wy);
  if (dot >= dd) {
    const cpp_int ux = v[4] - v[2], uy = v[5] - v[3];
    return within(ux * ux + uy * uy);
  }
  const cpp_int c = cross(dx, dy, wx, wy);
  return ((c * c) << (2 * k)) <= t2 * dd;
}

}  // namespace

bool within_tolerance(const Point& a, const Point& b, const Point& p) {
  return within_scaled_tolerance(a, b, p, 0);
}

bool within_own_tolerance(const Point& a, const Point& b, const Point& p) {
  return within_scaled_tolerance(a, b, p, 4);
}

bool ray_meets_segment(const Point& v, const Point& w1, const Point& w2, const Point& s0,
                       const Point& s1, const Point& p, const Point& q) {
  auto c = detail::to_common_integers<14>(
      {v.x, v.y, w1.x, w1.y, w2.x, w2.y, s0.x, s0.y, s1.x, s1.y, p.x, p.y, q.x, q.y});
  const cpp_int dx = c[2] + c[4] - 2 * c[0], dy = c[3] + c[5] - 2 * c[1];
  if (dx == 0 && dy == 0) throw std::invalid_argument("ray_meets_segment: zero direction");
  // The ray v + λ·d reaches the line p q at λ_e = ne / de (made de > 0).
  const cpp_int qpx = c[12] - c[10], qpy = c[13] - c[11];
  cpp_int ne = cross(c[10] - c[0], c[11] - c[1], qpx, qpy), de = cross(dx, dy, qpx, qpy);
  if (de < 0) ne = -ne, de = -de;
  if (de == 0 || ne <= 0)
    throw std::invalid_argument("ray_meets_segment: the ray does not cross the line ahead");
  // v + λ·d = s0 + μ·e with e = s1 - s0: crossing both sides with e and with d gives
  // λ = cross(s0 - v, e) / cross(d, e) and μ = cross(s0 - v, d) / cross(d, e).
  const cpp_int ex = c[8] - c[6], ey = c[9] - c[7], rx = c[6] - c[0], ry = c[7] - c[1];
  cpp_int den = cross(dx, dy, ex, ey);
  if (den != 0) {
    cpp_int nl = cross(rx, ry, ex, ey), nm = cross(rx, ry, dx, dy);
    if (den < 0) den = -den, nl = -nl, nm = -nm;
    return nl > 0 && nm >= 0 && nm <= den && nl * de <= ne * den;
  }
  if (cross(rx, ry, dx, dy) != 0) return false;  // parallel, off the ray's line
  // On the ray's line: the segment's ends at λ = τ / |d|², τ = (s - v) · d. It meets the part
  // (0, λ_e] of the ray when its larger end is past v and its smaller one not past λ_e.
  const cpp_int t0 = rx * dx + ry * dy, t1 = (c[8] - c[0]) * dx + (c[9] - c[1]) * dy;
  return std::max(t0, t1) > 0 && std::min(t0, t1) * de <= ne * (dx * dx + dy * dy);
}

}  // namespace circumspect::oracle
