# The measuring piece at tiny sizes: what it counts and what it certifies, never how fast.
circumspect_add_test(bench_tests bench SOURCES measure_test.cpp
  DEPS circumspect::bench circumspect::fuzz)

# scripts/readme-tables.sh on a fixture copy with markers (tiny sizes).
add_test(NAME bench.readme_tables
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/tests/readme_tables_test.sh
                 $<TARGET_FILE:circumspect> ${PROJECT_SOURCE_DIR})
set_tests_properties(bench.readme_tables PROPERTIES LABELS bench TIMEOUT 600)
