// fuzz_predicates: any bytes → points → every kernel but Naive agrees with the oracle on every
// orientation and incircle query over consecutive points; Naive agrees wherever its certificate
// says it may be trusted.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/decode.h"
#include "oracle/exact.h"
#include "predicates/kernel.h"

namespace {

using circumspect::Point;
namespace fz = circumspect::fuzz;
namespace pr = circumspect::predicates;
namespace oracle = circumspect::oracle;

void expect_same(const char* what, int got, int truth, const std::vector<Point>& points) {
  if (got != truth)
    fz::report_finding(std::string(what) + ": kernel says " + std::to_string(got) +
                           ", oracle says " + std::to_string(truth),
                       points);
}

template <class Kernel>
void check_kernel(const Point& a, const Point& b, const Point& c, const Point& d, int o, int s,
                  const std::vector<Point>& quad) {
  std::string k(Kernel::name);
  expect_same((k + " orient2d(a,b,c)").c_str(), Kernel::orient2d(a, b, c), o, quad);
  expect_same((k + " orient2d(c,a,b)").c_str(), Kernel::orient2d(c, a, b), o, quad);
  expect_same((k + " incircle(a,b,c,d)").c_str(), Kernel::incircle(a, b, c, d), s, quad);
  expect_same((k + " incircle(b,a,c,d)").c_str(), Kernel::incircle(b, a, c, d), -s, quad);
  expect_same((k + " orient3d_lifted(a,b,c,d)").c_str(), Kernel::orient3d_lifted(a, b, c, d), s,
              quad);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<Point> points = fz::decode_points(data, size, 16);
  for (std::size_t i = 0; i + 4 <= points.size(); ++i) {
    const Point &a = points[i], &b = points[i + 1], &c = points[i + 2], &d = points[i + 3];
    std::vector<Point> quad{a, b, c, d};
    int o = oracle::orient2d(a, b, c);
    int s = oracle::incircle(a, b, c, d);
    check_kernel<pr::Robust>(a, b, c, d, o, s, quad);
    check_kernel<pr::Exact>(a, b, c, d, o, s, quad);
    auto no = pr::naive_orient2d_certified(a, b, c);
    if (no.certified) expect_same("naive orient2d (certified)", no.sign, o, quad);
    auto ns = pr::naive_incircle_certified(a, b, c, d);
    if (ns.certified) expect_same("naive incircle (certified)", ns.sign, s, quad);
  }
  return 0;
}
