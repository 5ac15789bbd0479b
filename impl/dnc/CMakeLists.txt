circumspect_add_library(impl_dnc SOURCES dnc.cpp DEPS circumspect::core circumspect::predicates)
add_subdirectory(tests)
