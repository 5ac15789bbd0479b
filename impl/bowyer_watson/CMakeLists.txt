circumspect_add_library(impl_bowyer_watson SOURCES bowyer_watson.cpp DEPS circumspect::core circumspect::predicates)
add_subdirectory(tests)
