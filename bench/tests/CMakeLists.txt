# The measuring piece at tiny sizes: what it counts and what it certifies, never how fast.
circumspect_add_test(bench_tests bench SOURCES measure_test.cpp
  DEPS circumspect::bench circumspect::fuzz)
