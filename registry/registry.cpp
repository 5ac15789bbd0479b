#include "registry/registry.h"

#include "impl/bowyer_watson/bowyer_watson.h"
#include "impl/cdt/cdt.h"
#include "impl/cdt/refine.h"
#include "impl/dnc/dnc.h"
#include "impl/flip/flip.h"
#include "impl/lift/lift.h"
#include "impl/sweep/sweep.h"
#include "oracle/peers/peers.h"

namespace circumspect {

std::string_view kind_name(ImplKind kind) {
  switch (kind) {
    case ImplKind::dt: return "dt";
    case ImplKind::cdt: return "cdt";
    case ImplKind::refine: return "refine";
    case ImplKind::peer: return "peer";
  }
  return "?";
}

const std::vector<Implementation>& implementations() {
  static const std::vector<Implementation> all = {
      {"bowyer-watson", ImplKind::dt,
       "incremental Bowyer-Watson, BRIO order, ghost triangles (--kernel)",
       [](const Input& in, const Options& o) { return impl::bowyer_watson(in, o); }},
      {"dnc", ImplKind::dt, "Guibas-Stolfi divide and conquer on quad-edges (--kernel)",
       [](const Input& in, const Options& o) { return impl::dnc(in, o); }},
      {"flip", ImplKind::dt, "Lawson flips from a sorted-sweep triangulation (--kernel)",
       [](const Input& in, const Options& o) { return impl::flip(in, o); }},
      {"sweep", ImplKind::dt,
       "radial sweep-hull (s-hull, Delaunator) with flip legalisation (--kernel)",
       [](const Input& in, const Options& o) { return impl::sweep(in, o); }},
      {"lift", ImplKind::dt, "lower convex hull of the lifted points, own 3D hull (--kernel)",
       [](const Input& in, const Options& o) { return impl::lift(in, o); }},
      {"cdt", ImplKind::cdt,
       "constrained Delaunay of a PSLG: Lawson insertion, Sloan's segment flips, Steiner points "
       "at crossings, holes eaten (--kernel, --convex-hull, --no-steiner)",
       [](const Input& in, const Options& o) { return impl::cdt(in, o); }, "cdt"},
      {"refine", ImplKind::refine,
       "Delaunay refinement of the cdt mesh: Ruppert with off-centres and concentric shells "
       "(--min-angle, --max-area, --max-steiner, --convex-hull)",
       [](const Input& in, const Options& o) { return impl::refine(in, o); }, "quality"},
      {"cgal", ImplKind::peer,
       "CGAL Delaunay_triangulation_2, exact predicates inexact constructions kernel",
       [](const Input& in, const Options&) { return oracle::cgal_delaunay(in); }},
      {"cgal-cdt", ImplKind::peer,
       "CGAL Constrained_Delaunay_triangulation_2, Epick, crossing constraints split",
       [](const Input& in, const Options& o) {
         return oracle::cgal_constrained_delaunay(in, o.keep_convex_hull);
       },
       "cdt"},
      {"cgal-mesh", ImplKind::peer,
       "CGAL Delaunay_mesher_2 (--min-angle, --max-area as an edge bound)",
       [](const Input& in, const Options& o) {
         return oracle::cgal_mesh(in, o.min_angle_deg, o.max_area);
       },
       "quality"},
      {"qhull", ImplKind::peer,
       "Qhull (libqhull_r) lower hull of the lifted points, options d Qt Qc Qz, input centred and scaled",
       [](const Input& in, const Options&) { return oracle::qhull_delaunay(in); }},
  };
  return all;
}

const Implementation* find_implementation(std::string_view name) {
  for (const auto& impl : implementations())
    if (impl.name == name) return &impl;
  return nullptr;
}

}  // namespace circumspect
