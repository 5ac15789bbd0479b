circumspect_add_library(registry SOURCES registry.cpp DEPS circumspect::core circumspect::peers)
