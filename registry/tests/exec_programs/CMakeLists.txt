# External triangulators for registry/exec's tests and the CLI's, all in one build folder
# (EXEC_PROGRAMS_DIR): the shell scripts copied there as executables, the C++ ones built there.
set(EXEC_PROGRAMS_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
foreach(script segv.sh exit7.sh hang.sh garbage.sh silent.sh args.sh)
  configure_file(${script} ${CMAKE_CURRENT_BINARY_DIR}/${script} COPYONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                     WORLD_READ WORLD_EXECUTE)
endforeach()
add_executable(exec_good good.cpp)
target_link_libraries(exec_good PRIVATE circumspect::core circumspect::impl_dnc)
add_executable(exec_alloc alloc.cpp)
set_target_properties(exec_good exec_alloc PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
circumspect_warnings(exec_good)
circumspect_warnings(exec_alloc)
