# The fuzz targets, built with clang's libFuzzer, AddressSanitizer and UBSan. A project of its own because
# the main build uses g++: tests/CMakeLists.txt builds it as an external project and runs the targets.
cmake_minimum_required(VERSION 3.25)
project(cglab_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CGLAB_SOURCE_DIR "" CACHE PATH "the repository root")
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)

set(SANITIZE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
function(cglab_fuzz_target name source)
  cmake_parse_arguments(ARG "" "" "SOURCES;CORPUS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${CGLAB_SOURCE_DIR}/)
  add_executable(${name} ${source} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CGLAB_SOURCE_DIR})
  # tinygltf's class declarations depend on these: every file of the target sees them (mesh_parsers_impl.cpp)
  target_compile_definitions(${name} PRIVATE GLM_FORCE_CXX17 TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
  target_compile_options(${name} PRIVATE ${SANITIZE})
  target_link_options(${name} PRIVATE ${SANITIZE})
  target_link_libraries(${name} PRIVATE glm::glm nlohmann_json::nlohmann_json)
endfunction()

include(targets.cmake)
