circumspect_add_library(impl_flip SOURCES flip.cpp DEPS circumspect::core circumspect::predicates)
add_subdirectory(tests)
