find_package(Boost 1.74 REQUIRED)
circumspect_add_library(oracle SOURCES exact.cpp exact_extra.cpp angle_bound.cpp brute_force.cpp DEPS circumspect::core Boost::headers)
circumspect_strict_fp(circumspect_oracle)

# The peers: other people's triangulators, kept apart so that the exact oracle does not drag
# CGAL and Qhull into every part that checks.
find_package(CGAL REQUIRED)
find_package(Qhull REQUIRED)
circumspect_add_library(peers SOURCES peers/distinct.cpp peers/cgal_delaunay.cpp peers/qhull_delaunay.cpp peers/cgal_constrained.cpp
  DEPS circumspect::oracle CGAL::CGAL Qhull::qhull_r)

add_subdirectory(tests)
