#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "oracle/exact.h"
#include "oracle/peers/peers.h"

namespace circumspect::oracle {
namespace {

// Qhull writes its diagnostics to a FILE*; they are kept in memory for the error message.
class MemoryFile {
 public:
  MemoryFile() : file_(open_memstream(&buffer_, &size_)) {}
  ~MemoryFile() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  FILE* get() { return file_; }
  std::string text() {
    std::fflush(file_);
    return buffer_ ? std::string(buffer_, size_) : std::string();
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_;
};

bool all_collinear(const Input& input, const std::vector<uint32_t>& distinct) {
  if (distinct.size() < 3) return true;
  const Point &a = input.points[distinct[0]], &b = input.points[distinct[1]];
  for (std::size_t i = 2; i < distinct.size(); ++i)
    if (orient2d(a, b, input.points[distinct[i]]) != 0) return false;
  return true;
}

// Qhull works in floating point with tolerances relative to the input's extent, and rejects
// extents near the ends of the double range (its 'Qbb' scaling overflows). It is given its best
// chance: the points moved so that their bounding box is centred at the origin (rounded) and
// scaled by a power of two (exact) into [-1, 1]. Its triangles are mapped back to the original
// points, which are what the checkers judge.
std::vector<coordT> centred_unit_coordinates(const Input& input, const std::vector<uint32_t>& ids) {
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (uint32_t i : ids) {
    lo_x = std::min(lo_x, input.points[i].x), hi_x = std::max(hi_x, input.points[i].x);
    lo_y = std::min(lo_y, input.points[i].y), hi_y = std::max(hi_y, input.points[i].y);
  }
  double cx = lo_x / 2 + hi_x / 2, cy = lo_y / 2 + hi_y / 2;  // halves first: no overflow
  double extent = std::max({hi_x / 2 - lo_x / 2, hi_y / 2 - lo_y / 2});
  int e = 0;
  std::frexp(extent, &e);  // extent < 2^e
  std::vector<coordT> coords;
  coords.reserve(2 * ids.size());
  for (uint32_t i : ids) {
    coords.push_back(std::ldexp(input.points[i].x - cx, -e));
    coords.push_back(std::ldexp(input.points[i].y - cy, -e));
  }
  return coords;
}

}  // namespace

Mesh qhull_delaunay(const Input& input) {
  Mesh mesh;
  mesh.vertices = input.points;
  std::vector<uint32_t> distinct = distinct_point_indices(input.points);
  // Qhull rejects flat input with an error; DESIGN.md says it has no triangles. Decided exactly
  // here, so a Qhull error on input that is not flat stays an error.
  if (all_collinear(input, distinct)) return mesh;

  std::vector<coordT> coords = centred_unit_coordinates(input, distinct);
  MemoryFile errors;
  qhT qh_struct;
  qhT* qh = &qh_struct;
  qh_zero(qh, errors.get());
  char flags[] = "qhull d Qt Qc Qz";
  int status = qh_new_qhull(qh, 2, static_cast<int>(distinct.size()), coords.data(), False, flags,
                            nullptr, errors.get());
  if (status == 0) {
    facetT* facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      std::vector<uint32_t> corner;
      FOREACHvertex_(facet->vertices) {
        int id = qh_pointid(qh, vertex->point);
        if (id >= 0 && id < static_cast<int>(distinct.size())) corner.push_back(distinct[id]);
      }
      if (corner.size() != 3) continue;  // only the point at infinity of Qz can cause this
      Triangle t{corner[0], corner[1], corner[2]};
      // Qhull's vertex sets carry no planar orientation; make each triangle counter-clockwise.
      // A flat triangle stays as it is, for the checkers to flag.
      if (orient2d(input.points[t[0]], input.points[t[1]], input.points[t[2]]) < 0)
        std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (status != 0) throw std::runtime_error("qhull failed (status " + std::to_string(status) +
                                            "): " + errors.text());
  return mesh;
}

}  // namespace circumspect::oracle
