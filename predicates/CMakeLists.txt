find_package(PkgConfig REQUIRED)
circumspect_add_library(predicates SOURCES kernel.cpp naive.cpp robust.cpp exact.cpp DEPS circumspect::core)
circumspect_strict_fp(circumspect_predicates)
add_subdirectory(tests)
