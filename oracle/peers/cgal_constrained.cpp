#include <cmath>
#include <cstdint>
#include <limits>
#include <list>
#include <queue>
#include <vector>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "oracle/peers/peers.h"

namespace circumspect::oracle {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// Vertices the library creates itself (intersections, refinement points) keep the sentinel.
struct VertexInfo {
  uint32_t index = std::numeric_limits<uint32_t>::max();
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Face = Cdt::Face_handle;

// The first copies at once, so that CGAL sorts them along its spatial curve (a range insert,
// as CGAL's users would call it; one insert per point is several times slower). Only first
// copies are handed over: a range insert of a duplicate would overwrite the first one's info.
void insert_input(Cdt& cdt, const Input& input) {
  std::vector<uint32_t> first = first_copies(input.points);
  std::vector<std::pair<K::Point_2, VertexInfo>> distinct;
  for (uint32_t i = 0; i < first.size(); ++i)
    if (first[i] == i)
      distinct.push_back({K::Point_2(input.points[i].x, input.points[i].y), VertexInfo{i}});
  cdt.insert(distinct.begin(), distinct.end());
  std::vector<Cdt::Vertex_handle> handle(input.points.size());
  for (auto v : cdt.finite_vertex_handles()) handle[v->info().index] = v;
  for (uint32_t i = 0; i < first.size(); ++i) handle[i] = handle[first[i]];
  for (const Segment& s : input.segments)
    if (s[0] < handle.size() && s[1] < handle.size() && handle[s[0]] != handle[s[1]])
      cdt.insert_constraint(handle[s[0]], handle[s[1]]);
}

// Marks with in_domain(false) every face reachable, without crossing a constraint, from the
// infinite faces (when `from_outside`) or from a face containing a hole seed.
void mark_removed(Cdt& cdt, const Input& input, bool from_outside) {
  for (Face f : cdt.all_face_handles()) f->set_in_domain(true);
  std::queue<Face> todo;
  if (from_outside)
    for (Face f : cdt.all_face_handles())
      if (cdt.is_infinite(f)) todo.push(f);
  // A seed outside the hull removes nothing (Triangle's rule and ours): CGAL's locate gives an
  // infinite face there, and a flood from it would remove every face not fenced by segments.
  for (const Point& h : input.holes) {
    const Face f = cdt.locate(K::Point_2(h.x, h.y));
    if (!cdt.is_infinite(f)) todo.push(f);
  }
  while (!todo.empty()) {
    Face f = todo.front();
    todo.pop();
    if (!f->is_in_domain()) continue;
    f->set_in_domain(false);
    for (int i = 0; i < 3; ++i)
      if (!cdt.is_constrained({f, i}) && f->neighbor(i)->is_in_domain()) todo.push(f->neighbor(i));
  }
}

Mesh to_mesh(Cdt& cdt, const Input& input) {
  Mesh mesh;
  mesh.vertices = input.points;
  for (auto v : cdt.finite_vertex_handles())
    if (v->info().index == std::numeric_limits<uint32_t>::max()) {
      v->info().index = static_cast<uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back({v->point().x(), v->point().y()});
    }
  if (cdt.dimension() < 2) return mesh;
  for (Face f : cdt.finite_face_handles())
    if (f->is_in_domain())
      mesh.triangles.push_back({f->vertex(0)->info().index, f->vertex(1)->info().index,
                                f->vertex(2)->info().index});
  // Only the constrained edges that border a kept face: one inside a removed region (a hole,
  // the carved exterior) is no edge of the mesh.
  for (auto e : cdt.finite_edges()) {
    if (!cdt.is_constrained(e)) continue;
    auto kept = [&](Face f) { return !cdt.is_infinite(f) && f->is_in_domain(); };
    if (!kept(e.first) && !kept(e.first->neighbor(e.second))) continue;
    mesh.segments.push_back({e.first->vertex(Cdt::cw(e.second))->info().index,
                             e.first->vertex(Cdt::ccw(e.second))->info().index});
  }
  return mesh;
}

}  // namespace

Mesh cgal_constrained_delaunay(const Input& input, bool keep_convex_hull) {
  Cdt cdt;
  insert_input(cdt, input);
  if (cdt.dimension() == 2)
    mark_removed(cdt, input, !keep_convex_hull && !input.segments.empty());
  return to_mesh(cdt, input);
}

Mesh cgal_mesh(const Input& input, double min_angle_deg, double max_area) {
  Cdt cdt;
  insert_input(cdt, input);
  if (cdt.dimension() == 2) {
    double s = std::sin(min_angle_deg * M_PI / 180);
    double size = max_area > 0 ? std::sqrt(4 * max_area / std::sqrt(3.0)) : 0;
    CGAL::Delaunay_mesher_2<Cdt, CGAL::Delaunay_mesh_size_criteria_2<Cdt>> mesher(
        cdt, CGAL::Delaunay_mesh_size_criteria_2<Cdt>(s * s, size));
    // Seeds mark the regions not to mesh; the outside is never meshed.
    std::list<K::Point_2> seeds;
    for (const Point& h : input.holes) seeds.emplace_back(h.x, h.y);
    mesher.set_seeds(seeds.begin(), seeds.end(), false);
    mesher.refine_mesh();
  }
  return to_mesh(cdt, input);
}

}  // namespace circumspect::oracle
