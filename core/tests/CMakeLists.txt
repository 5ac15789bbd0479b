circumspect_add_test(core_tests core SOURCES
  number_test.cpp
  io_triangle_test.cpp
  io_off_json_test.cpp
  io_robustness_test.cpp
  io_test.cpp
  svg_test.cpp
  DEPS circumspect::core)
