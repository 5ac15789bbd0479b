circumspect_add_library(properties SOURCES
  boundary.cpp
  check.cpp
  constrained_global.cpp
  constraints.cpp
  crossings.cpp
  context.cpp
  delaunay.cpp
  describe.cpp
  domain.cpp
  euler.cpp
  hull.cpp
  input_points.cpp
  local_mesh.cpp
  quality.cpp
  same_subdivision.cpp
  mesh_grid.cpp
  segment_index.cpp
  topology.cpp
  valid.cpp
  valid_structure.cpp
  vertices.cpp
  violations.cpp
  DEPS circumspect::core circumspect::oracle
)
circumspect_strict_fp(circumspect_properties)
add_subdirectory(tests)
