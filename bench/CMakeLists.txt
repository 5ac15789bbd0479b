# circumspect::bench, the measuring piece (measure.h: best-of-K timing, the heap high-water,
# the exact verdict; heap.h: the counted heap) is always built: `circumspect bench` uses it.
# It sits beside circumspect::campaign: it runs implementations through the registry and
# certifies them with the checkers.
circumspect_add_library(bench SOURCES heap.cpp measure.cpp tables.cpp
  DEPS circumspect::core circumspect::registry circumspect::properties circumspect::campaign
  circumspect::fuzz)
if(CIRCUMSPECT_TESTS)
  add_subdirectory(tests)
endif()

if(NOT CIRCUMSPECT_BENCH)
  return()
endif()

# Benchmarks: built (not run) with the project; run by hand in a Release build, e.g.
#   cmake -G Ninja -DCMAKE_BUILD_TYPE=Release <src> && ninja bench_predicates && ./bench/bench_predicates
find_package(CGAL REQUIRED)
add_executable(bench_predicates predicates_bench.cpp)
target_link_libraries(bench_predicates PRIVATE circumspect::predicates circumspect::oracle circumspect::fuzz CGAL::CGAL)
circumspect_warnings(bench_predicates)

add_executable(bench_check check_bench.cpp)
target_link_libraries(bench_check PRIVATE circumspect::properties circumspect::peers circumspect::fuzz)
circumspect_warnings(bench_check)

add_executable(bench_oracle oracle_bench.cpp)
target_link_libraries(bench_oracle PRIVATE circumspect::oracle)
circumspect_warnings(bench_oracle)

add_executable(bench_triangulate triangulate_bench.cpp)
target_link_libraries(bench_triangulate PRIVATE circumspect::bench circumspect::impl_flip circumspect::fuzz)
circumspect_warnings(bench_triangulate)

add_executable(bench_cdt cdt_bench.cpp)
target_link_libraries(bench_cdt PRIVATE circumspect::bench circumspect::impl_cdt circumspect::fuzz)
circumspect_warnings(bench_cdt)

add_executable(bench_refine refine_bench.cpp)
target_link_libraries(bench_refine PRIVATE circumspect::bench circumspect::impl_cdt circumspect::campaign)
circumspect_warnings(bench_refine)
