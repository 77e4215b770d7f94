include(GoogleTest)

# Tests find the binary and their scratch folder through these.
set(TEST_DEFS CGLAB_BINARY="$<TARGET_FILE:cglab>" CGLAB_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)

function(cglab_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cglab_chapters cglab_common GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${TEST_DEFS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

cglab_test(unit_tests unit/params_test.cpp unit/geometry_test.cpp unit/program_test.cpp)
cglab_test(render_tests render/procedural_bump_test.cpp)
cglab_test(ui_tests ui/panel_test.cpp)
cglab_test(cli_tests cli/cli_test.cpp)
add_dependencies(cli_tests cglab)
add_dependencies(ui_tests cglab)
