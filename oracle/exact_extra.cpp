#include "oracle/exact_extra.h"

#include <algorithm>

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

}  // namespace circumspect::oracle
