#include <utility>
#include <vector>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "oracle/peers/peers.h"

namespace circumspect::oracle {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
}  // namespace

Mesh cgal_delaunay(const Input& input) {
  Mesh mesh;
  mesh.vertices = input.points;
  std::vector<std::pair<K::Point_2, uint32_t>> points;
  for (uint32_t i : distinct_point_indices(input.points))
    points.emplace_back(K::Point_2(input.points[i].x, input.points[i].y), i);
  Delaunay dt;
  dt.insert(points.begin(), points.end());  // spatially sorted insertion, keeps each info
  if (dt.dimension() < 2) return mesh;
  mesh.triangles.reserve(dt.number_of_faces());
  for (auto f : dt.finite_face_handles())  // CGAL's faces are counter-clockwise
    mesh.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return mesh;
}

}  // namespace circumspect::oracle
