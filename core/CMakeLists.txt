circumspect_add_library(core SOURCES
  error.cpp
  io.cpp
  io_json.cpp
  io_off.cpp
  io_triangle.cpp
  line_reader.cpp
  number.cpp
  svg.cpp
)
add_subdirectory(tests)
