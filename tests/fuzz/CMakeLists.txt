# libFuzzer targets (clang's, from Debian's clang package), one parser each, label `fuzz`.
#   cglab_fuzz_target(NAME SOURCE [CORPUS folders...])
# builds NAME from SOURCE (which defines LLVMFuzzerTestOneInput) linked with the framework, and adds the CTest
# test fuzz_NAME: CGLAB_FUZZ_SECONDS of fuzzing from the committed seeds in tests/fuzz/corpus/NAME/ and the
# CORPUS folders (files no one here wrote), new inputs kept in the build tree (fuzz-corpus/NAME), a crash
# written to fuzz-artifacts/ and failing the test.
# Every crash found becomes a test of its own in tests/unit/ (and its input a seed here).
set(CGLAB_FUZZ_SECONDS 30 CACHE STRING "seconds each fuzz target runs in the test suite")

function(cglab_fuzz_target NAME SOURCE)
  cmake_parse_arguments(ARG "" "" "CORPUS" ${ARGN})
  foreach(dir ${ARG_CORPUS})
    if(NOT IS_DIRECTORY ${dir})
      message(FATAL_ERROR "fuzz corpus ${dir} is missing: install its Debian package (./cglab does: assimp-testmodels)")
    endif()
  endforeach()
  add_executable(${NAME} ${SOURCE})
  target_link_libraries(${NAME} PRIVATE cglab_benches cglab_steps cglab_commands cglab_lesson)
  target_compile_options(${NAME} PRIVATE -fsanitize=fuzzer)
  target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${NAME})
  set(grown ${CMAKE_BINARY_DIR}/fuzz-corpus/${NAME})
  set(artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts)
  file(MAKE_DIRECTORY ${grown} ${artifacts})
  add_test(NAME fuzz_${NAME}
           COMMAND ${NAME} -max_total_time=${CGLAB_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
                   -artifact_prefix=${artifacts}/${NAME}- ${grown} ${seeds} ${ARG_CORPUS})
  set_tests_properties(fuzz_${NAME} PROPERTIES LABELS fuzz TIMEOUT 1200)
endfunction()

cglab_fuzz_target(npz npz_fuzz.cpp)
cglab_fuzz_target(figures_toml figures_toml_fuzz.cpp)
cglab_fuzz_target(assignment_toml assignment_toml_fuzz.cpp)
cglab_fuzz_target(png_metadata png_metadata_fuzz.cpp)
cglab_fuzz_target(set_values set_values_fuzz.cpp)
cglab_fuzz_target(obj obj_fuzz.cpp CORPUS /usr/share/assimp/models/OBJ /usr/share/assimp/models/invalid)
cglab_fuzz_target(gltf gltf_fuzz.cpp CORPUS /usr/share/assimp/models/glTF2)
