circumspect_add_library(impl_cdt SOURCES cdt.cpp refine.cpp DEPS circumspect::core circumspect::predicates)
add_subdirectory(tests)
