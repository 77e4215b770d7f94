include(GoogleTest)

# Tests find the binary and their scratch folder through these.
set(TEST_DEFS CGLAB_BINARY="$<TARGET_FILE:cglab>" CGLAB_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)

# One test binary per folder (unit, render, cli, ui); every *_test.cpp in it belongs to it.
foreach(kind unit render cli ui)
  file(GLOB sources CONFIGURE_DEPENDS ${kind}/*_test.cpp)
  add_executable(${kind}_tests ${sources})
  target_link_libraries(${kind}_tests PRIVATE cglab_chapters cglab_common GTest::gtest_main)
  target_compile_definitions(${kind}_tests PRIVATE ${TEST_DEFS})
  add_dependencies(${kind}_tests cglab)  # cli and ui tests run the binary
  # every test runs with a debug context, so that GL errors are counted (debugErrorCount), and in English
  # whatever the locale (the tests that check Chinese choose it)
  gtest_discover_tests(${kind}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${kind} ENVIRONMENT CGLAB_GL_DEBUG=1
                       ENVIRONMENT_MODIFICATION CGLAB_LANG=set:en)
endforeach()

if(CGLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
