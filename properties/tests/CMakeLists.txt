# The test-only triangulator (triangulate.cpp) uses the oracle's predicates only; never
# predicates/ or impl/.
circumspect_add_test(properties_tests properties SOURCES
  triangulate.cpp
  bowtie_test.cpp
  check_test.cpp
  constraints_test.cpp
  constrained_global_test.cpp
  crossings_test.cpp
  delaunay_test.cpp
  domain_test.cpp
  euler_test.cpp
  hull_test.cpp
  index_base_test.cpp
  quality_test.cpp
  relabel_test.cpp
  mesh_grid_test.cpp
  piecewise_test.cpp
  same_subdivision_test.cpp
  valid_test.cpp
  vertices_test.cpp
  DEPS circumspect::properties)
