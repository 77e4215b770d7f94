include(GoogleTest)

# Tests find the binary and their scratch folder through these.
set(TEST_DEFS CGLAB_BINARY="$<TARGET_FILE:cglab>" CGLAB_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)

# One test binary per folder; every *_test.cpp in it belongs to it. Its tests carry `label`.
function(cglab_test_binary folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  add_executable(${folder}_tests ${sources})
  target_link_libraries(${folder}_tests PRIVATE cglab_chapters cglab_common GTest::gtest_main)
  target_compile_definitions(${folder}_tests PRIVATE ${TEST_DEFS})
  add_dependencies(${folder}_tests cglab)  # cli and ui tests run the binary
  # every test runs with a debug context, so that GL errors are counted (debugErrorCount), and in English
  # whatever the locale (the tests that check Chinese choose it)
  gtest_discover_tests(${folder}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} ENVIRONMENT CGLAB_GL_DEBUG=1
                       ENVIRONMENT_MODIFICATION CGLAB_LANG=set:en)
endfunction()
foreach(kind unit render cli ui)
  cglab_test_binary(${kind} ${kind})
endforeach()
# The allocation count replaces operator new and delete for its whole binary: one of its own, so that the
# other render tests keep the sanitizer's allocator and its checks. Render tests all the same.
cglab_test_binary(allocation render)

# The mutation check (tests/mutation/): each step's render tests against that step's wrong shaders, one CTest
# test a step (label mutation), run by ctest -j2 beside the rest. Not under the sanitizers: what it checks is
# the tests' power, which a sanitized build does not change, at 2-3x the time.
add_executable(mutation_check mutation/mutation_check.cpp)
target_link_libraries(mutation_check PRIVATE cglab_common)
add_dependencies(mutation_check render_tests)
file(GLOB mutant_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mutation/*.toml)
foreach(file ${mutant_files})
  get_filename_component(step ${file} NAME_WLE)  # 10.1.toml: 10.1
  add_test(NAME mutants.${step} COMMAND mutation_check $<TARGET_FILE:render_tests> ${file})
  set_tests_properties(mutants.${step} PROPERTIES LABELS mutation TIMEOUT 1500)
endforeach()
# The check itself: mutants that change nothing a test sees must be reported as survivors, and fail it.
add_test(NAME mutants.self COMMAND mutation_check $<TARGET_FILE:render_tests> ${CMAKE_CURRENT_SOURCE_DIR}/mutation/self/equivalent.toml)
set_tests_properties(mutants.self PROPERTIES LABELS mutation PASS_REGULAR_EXPRESSION "5 of 5 mutants passed every test")

if(CGLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
