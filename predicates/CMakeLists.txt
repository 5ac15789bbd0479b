find_package(PkgConfig REQUIRED)
# GMP for the last exact tier only (bigint.cpp). Deliberately not Boost: the oracle uses
# Boost.Multiprecision, and predicates must share nothing with the oracle.
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
circumspect_add_library(predicates SOURCES
  kernel.cpp
  naive.cpp
  robust.cpp
  exact.cpp
  adaptive.cpp
  expansion.cpp
  bigint.cpp
  construct.cpp
  DEPS circumspect::core)
target_link_libraries(circumspect_predicates PRIVATE PkgConfig::GMP)
circumspect_strict_fp(circumspect_predicates)
add_subdirectory(tests)
