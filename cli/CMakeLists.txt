find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(circumspect main.cpp commands.cpp)
target_link_libraries(circumspect PRIVATE circumspect::registry circumspect::properties circumspect::fuzz
  circumspect::core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(circumspect PRIVATE CIRCUMSPECT_VERSION="${PROJECT_VERSION}")
circumspect_warnings(circumspect)

if(CIRCUMSPECT_TESTS)
  add_test(NAME cli.contract
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:circumspect>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.contract PROPERTIES LABELS cli)
endif()
