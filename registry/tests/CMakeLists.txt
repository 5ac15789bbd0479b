# Every registered implementation of ours, certified by the exact checkers and compared with CGAL;
# and external programs (exec:), with programs that behave and misbehave in exec_programs/.
if(CIRCUMSPECT_TESTS)
  add_subdirectory(exec_programs)
endif()
circumspect_add_test(registry_tests impl SOURCES registry_test.cpp dt_impls_test.cpp cdt_impls_test.cpp
  refine_impls_test.cpp exec_test.cpp
  DEPS circumspect::registry circumspect::impl_cdt circumspect::properties circumspect::fuzz)
if(CIRCUMSPECT_TESTS)
  target_compile_definitions(registry_tests PRIVATE
    CIRCUMSPECT_EXEC_PROGRAMS_DIR="${EXEC_PROGRAMS_DIR}")
  add_dependencies(registry_tests exec_good exec_alloc)
endif()
