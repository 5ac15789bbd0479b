# Every registered implementation of ours, certified by the exact checkers and compared with CGAL.
circumspect_add_test(registry_tests impl SOURCES registry_test.cpp dt_impls_test.cpp cdt_impls_test.cpp
  refine_impls_test.cpp
  DEPS circumspect::registry circumspect::impl_cdt circumspect::properties circumspect::fuzz)
