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
  # every test runs with a debug context, so that GL errors are counted (debugErrorCount)
  gtest_discover_tests(${kind}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${kind} ENVIRONMENT CGLAB_GL_DEBUG=1)
endforeach()

# Fuzzing the parsers (tests/fuzz): the targets are built with clang's libFuzzer in build/fuzz, an external
# project, and each runs for a bounded time as the CTest test fuzz.NAME (label fuzz).
find_program(CGLAB_CLANGXX clang++)
if(CGLAB_CLANGXX)
  set(fuzz_default ON)
else()
  set(fuzz_default OFF)
endif()
option(CGLAB_FUZZ "build and run the libFuzzer targets of tests/fuzz (needs clang)" ${fuzz_default})
set(CGLAB_FUZZ_SECONDS 30 CACHE STRING "how long each fuzz test runs, in seconds")
if(CGLAB_FUZZ)
  if(NOT CGLAB_CLANGXX)
    message(FATAL_ERROR "CGLAB_FUZZ needs clang++ (Debian package clang); install it or pass -DCGLAB_FUZZ=OFF")
  endif()
  include(ExternalProject)
  ExternalProject_Add(fuzzers
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${CGLAB_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
               -DCGLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)

  # The first corpus folder is libFuzzer's writable one (in the build tree); crashes land in fuzz-artifacts.
  function(cglab_fuzz_target name source)
    cmake_parse_arguments(ARG "" "" "SOURCES;CORPUS" ${ARGN})
    set(work ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
    file(MAKE_DIRECTORY ${work} ${CMAKE_BINARY_DIR}/fuzz-artifacts)
    add_test(NAME fuzz.${name}
             COMMAND ${CMAKE_BINARY_DIR}/fuzz/${name} -max_total_time=${CGLAB_FUZZ_SECONDS} -timeout=20
                     -rss_limit_mb=4096 -max_len=131072 -print_final_stats=1
                     -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-artifacts/${name}-
                     ${work} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name} ${ARG_CORPUS})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
  endfunction()
  include(fuzz/targets.cmake)
endif()
