circumspect_add_library(impl_sweep SOURCES sweep.cpp DEPS circumspect::core circumspect::predicates)
add_subdirectory(tests)
