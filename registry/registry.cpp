#include "registry/registry.h"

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
      {"cgal", ImplKind::peer,
       "CGAL Delaunay_triangulation_2, exact predicates inexact constructions kernel",
       [](const Input& in, const Options&) { return oracle::cgal_delaunay(in); }},
      {"qhull", ImplKind::peer,
       "Qhull (libqhull_r) lower hull of the lifted points, options d Qt Qbb Qc Qz",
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
