find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(circumspect main.cpp commands.cpp bench.cpp)
target_link_libraries(circumspect PRIVATE circumspect::bench circumspect::registry circumspect::properties circumspect::campaign circumspect::fuzz
  circumspect::core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(circumspect PRIVATE CIRCUMSPECT_VERSION="${PROJECT_VERSION}"
  CIRCUMSPECT_CORPUS_DIR="${PROJECT_SOURCE_DIR}/corpus")
circumspect_warnings(circumspect)

if(CIRCUMSPECT_TESTS)
  add_test(NAME cli.contract
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:circumspect>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/registry/tests/exec_programs)
  set_tests_properties(cli.contract PROPERTIES LABELS cli)
endif()

if(CIRCUMSPECT_TESTS)
  # The main job as CI runs it: the default campaign must finish with a clean matrix. Findings
  # would be saved in the build tree, not in the source corpus.
  add_test(NAME cli.run_default
           COMMAND circumspect run --save ${CMAKE_CURRENT_BINARY_DIR}/run-findings
                   --junit ${CMAKE_CURRENT_BINARY_DIR}/run.junit.xml)
  set_tests_properties(cli.run_default PROPERTIES LABELS cli TIMEOUT 600)
endif()
