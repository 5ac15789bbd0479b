find_package(Boost 1.74 REQUIRED)
circumspect_add_library(oracle SOURCES exact.cpp DEPS circumspect::core Boost::headers)
add_subdirectory(tests)
circumspect_strict_fp(circumspect_oracle)
