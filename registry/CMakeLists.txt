circumspect_add_library(registry SOURCES registry.cpp DEPS circumspect::core circumspect::peers
  circumspect::impl_bowyer_watson circumspect::impl_dnc)
add_subdirectory(tests)
