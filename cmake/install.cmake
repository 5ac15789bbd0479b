# `cmake --install BUILD --prefix P` gives a CMake package: find_package(circumspect) in a
# user's project, then circumspect::properties, circumspect::fuzz, ... as inside this tree.
#
# Three export sets, so that a user pays only for the dependencies of what they link:
#   circumspectTargets         every library but the ones below (core, predicates, oracle,
#                              properties, fuzz, impl_*): Boost headers and GMP.
#   circumspectRegistryTargets component `registry`: peers, registry, campaign (CGAL, Qhull,
#                              nlohmann-json).
#   circumspectCatch2Targets   component `catch2`: the header-only matchers (Catch2 2.13).
# circumspectConfig.cmake loads the first always and a component only when asked for:
# find_package(circumspect REQUIRED COMPONENTS catch2 registry).
# The libraries are static by default, so their private dependencies (GMP for predicates,
# nlohmann-json for campaign) are link dependencies of the package and found by the config too.

include(CMakePackageConfigHelpers)

set(circumspect_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/circumspect)
set(circumspect_registry_libraries peers registry campaign)

get_property(circumspect_libraries GLOBAL PROPERTY CIRCUMSPECT_LIBRARIES)
set(circumspect_base_targets "")
set(circumspect_registry_targets "")
foreach(name IN LISTS circumspect_libraries)
  # circumspect::bench is the `circumspect bench` command's measuring piece, not for users: its
  # heap.cpp replaces malloc and friends (to count the heap), which no user's program should
  # get by linking a library.
  if(name STREQUAL "bench")
    continue()
  endif()
  if(name IN_LIST circumspect_registry_libraries)
    list(APPEND circumspect_registry_targets circumspect_${name})
  else()
    list(APPEND circumspect_base_targets circumspect_${name})
  endif()
endforeach()

install(TARGETS ${circumspect_base_targets} EXPORT circumspectTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT circumspectTargets NAMESPACE circumspect:: DESTINATION ${circumspect_cmake_dir})

install(TARGETS ${circumspect_registry_targets} EXPORT circumspectRegistryTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT circumspectRegistryTargets NAMESPACE circumspect::
  DESTINATION ${circumspect_cmake_dir})

set(circumspect_components registry)
if(TARGET circumspect_catch2)
  install(TARGETS circumspect_catch2 EXPORT circumspectCatch2Targets)
  install(EXPORT circumspectCatch2Targets NAMESPACE circumspect::
    DESTINATION ${circumspect_cmake_dir})
  list(APPEND circumspect_components catch2)
endif()

# Headers keep their part paths: P/include/circumspect/properties/check.h. Every header of a
# part is installed (public headers include detail ones and template implementations); tests
# and fuzz targets are not part of the package.
foreach(part core predicates oracle impl properties registry fuzz testing)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${part} DESTINATION ${CIRCUMSPECT_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.h"
    PATTERN tests EXCLUDE
    PATTERN targets EXCLUDE)
endforeach()

if(TARGET circumspect)
  install(TARGETS circumspect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/circumspectConfig.cmake.in
  ${PROJECT_BINARY_DIR}/circumspectConfig.cmake
  INSTALL_DESTINATION ${circumspect_cmake_dir})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/circumspectConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/circumspectConfig.cmake
              ${PROJECT_BINARY_DIR}/circumspectConfigVersion.cmake
  DESTINATION ${circumspect_cmake_dir})
