circumspect_add_library(registry SOURCES registry.cpp exec.cpp DEPS circumspect::core circumspect::peers
  circumspect::impl_bowyer_watson circumspect::impl_dnc circumspect::impl_flip
  circumspect::impl_sweep circumspect::impl_lift circumspect::impl_cdt)
add_subdirectory(tests)
