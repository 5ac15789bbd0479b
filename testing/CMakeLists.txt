# circumspect::catch2: header-only Catch2 matchers over the checkers (catch2.h). Defined only
# where Catch2 2.13 is found; installed as the package's `catch2` component (cmake/install.cmake).
if(NOT TARGET Catch2::Catch2)
  find_package(Catch2 2.13 QUIET)
endif()
if(NOT TARGET Catch2::Catch2)
  message(STATUS "Catch2 not found: no circumspect::catch2")
  return()
endif()

add_library(circumspect_catch2 INTERFACE)
add_library(circumspect::catch2 ALIAS circumspect_catch2)
set_target_properties(circumspect_catch2 PROPERTIES EXPORT_NAME catch2)
target_include_directories(circumspect_catch2 INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CIRCUMSPECT_INSTALL_INCLUDEDIR}>)
target_link_libraries(circumspect_catch2 INTERFACE circumspect::properties Catch2::Catch2)

add_subdirectory(tests)
