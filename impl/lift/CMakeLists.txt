circumspect_add_library(impl_lift SOURCES lift.cpp DEPS circumspect::core circumspect::predicates)
add_subdirectory(tests)
