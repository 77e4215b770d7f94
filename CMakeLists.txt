cmake_minimum_required(VERSION 3.25)
project(cglab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra)

# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (`./cglab test` builds build-asan/ so,
# with clang, and runs the suite there after the normal one). Any report fails the test that caused it.
option(CGLAB_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(CGLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets of the parsers (tests/fuzz/), label `fuzz`: needs clang (Debian's clang package).
option(CGLAB_FUZZ "build the libFuzzer targets (clang only)" OFF)
if(CGLAB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CGLAB_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
if(CGLAB_FUZZ)  # coverage for the fuzzers in every object they link (the parsers live in cglab_common)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Headless rendering: egl (EGL's surfaceless platform, Linux; the default) or glfw (a hidden GLFW window, where
# there is no EGL: macOS, Windows). The glfw path is in every build (CGLAB_HEADLESS=glfw in the environment
# picks it, as its tests do); -DCGLAB_HEADLESS=glfw builds without EGL and GLX (docs/architecture.md).
set(CGLAB_HEADLESS egl CACHE STRING "headless rendering: egl (Linux) or glfw (macOS, Windows)")
set_property(CACHE CGLAB_HEADLESS PROPERTY STRINGS egl glfw)
find_package(PkgConfig REQUIRED)
if(CGLAB_HEADLESS STREQUAL "egl")
  pkg_check_modules(DEPS REQUIRED IMPORTED_TARGET glfw3 egl glx OpenImageIO imgui)
  set(CGLAB_GLX 1)
elseif(CGLAB_HEADLESS STREQUAL "glfw")
  pkg_check_modules(DEPS REQUIRED IMPORTED_TARGET glfw3 OpenImageIO imgui)
  pkg_check_modules(GLX IMPORTED_TARGET glx)  # where there is one: the window's partial presentation
  set(CGLAB_GLX ${GLX_FOUND})
else()
  message(FATAL_ERROR "CGLAB_HEADLESS=${CGLAB_HEADLESS}: choose egl or glfw")
endif()
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)  # the command line, header-only
find_package(GTest REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)  # Debian builds tinygltf as a shared library (README.Debian)
find_package(ZLIB REQUIRED)  # .npz archives (the DEM asset) are zips of deflated .npy arrays
find_program(GLAD glad REQUIRED)

# glad 2 loaders, generated into the build tree from Debian's python3-glad (never committed). One loader for
# the two APIs CG Lab runs on, merged: desktop GL up to 4.1 core (a Mac's last) and OpenGL ES up to 3.0
# (WebGL2's), so that a call beyond both does not compile (docs/architecture.md, "GL tiers"). What a newer
# context adds is an extension, loaded and called only where the context reports it: debug output, storage
# buffers and their barrier, anisotropic filtering.
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(GLAD_EXTENSIONS GL_KHR_debug,GL_ARB_shader_storage_buffer_object,GL_ARB_shader_image_load_store,GL_EXT_texture_filter_anisotropic,GL_EXT_color_buffer_float,GL_OES_texture_float_linear,EGL_EXT_platform_base,EGL_MESA_platform_surfaceless,EGL_KHR_create_context,EGL_KHR_surfaceless_context)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/src/egl.c ${GLAD_DIR}/include/glad/gl.h ${GLAD_DIR}/include/glad/egl.h
  COMMAND ${GLAD} --api gl:core=4.1,gles2=3.0,egl=1.5 --merge --extensions ${GLAD_EXTENSIONS}
          --out-path ${GLAD_DIR} --reproducible --quiet c --loader
  COMMENT "Generating glad loaders (GL 4.1 core and OpenGL ES 3.0 merged, EGL 1.5)"
  VERBATIM)
add_library(glad STATIC ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/src/egl.c)
target_include_directories(glad PUBLIC ${GLAD_DIR}/include)
target_link_libraries(glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB_RECURSE COMMON_SOURCES CONFIGURE_DEPENDS common/*.cpp)
list(FILTER COMMON_SOURCES EXCLUDE REGEX "common/app/main\\.cpp$")
if(NOT CGLAB_HEADLESS STREQUAL "egl")
  list(FILTER COMMON_SOURCES EXCLUDE REGEX "common/gl/egl_context\\.cpp$")
endif()
# OBJECT, like the chapters: benchmarks register themselves through static objects too
add_library(cglab_common OBJECT ${COMMON_SOURCES})
target_include_directories(cglab_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(cglab_common PUBLIC glad PkgConfig::DEPS glm::glm nlohmann_json::nlohmann_json CLI11::CLI11
                      tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF ZLIB::ZLIB)
if(CGLAB_HEADLESS STREQUAL "glfw" AND GLX_FOUND)
  target_link_libraries(cglab_common PUBLIC PkgConfig::GLX)
endif()
target_compile_definitions(cglab_common PUBLIC
  CGLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CGLAB_VERSION="${PROJECT_VERSION}"
  CGLAB_BUILD_DIR="${CMAKE_BINARY_DIR}"
  GLFW_INCLUDE_NONE GLM_FORCE_CXX17
  CGLAB_EGL=$<BOOL:$<STREQUAL:${CGLAB_HEADLESS},egl>> CGLAB_GLX=$<BOOL:${CGLAB_GLX}>)

# Steps register themselves through static objects: an OBJECT library keeps them all linked.
file(GLOB_RECURSE CHAPTER_SOURCES CONFIGURE_DEPENDS chapters/*.cpp)
add_library(cglab_chapters OBJECT ${CHAPTER_SOURCES})
target_link_libraries(cglab_chapters PUBLIC cglab_common)

# The text catalogues (docs/architecture.md, "Languages"), compiled in: each folder's text.toml becomes a
# registration in the library of that folder.
function(cglab_embed_texts target tree)
  file(GLOB_RECURSE catalogues CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${tree}/*/text.toml)
  foreach(file ${catalogues})
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${file})
    get_filename_component(folder ${rel} DIRECTORY)
    string(MAKE_C_IDENTIFIER ${folder} id)
    set(out ${CMAKE_BINARY_DIR}/texts/${id}.cpp)
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DNAME=${folder} -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
      DEPENDS ${file} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake VERBATIM)
    target_sources(${target} PRIVATE ${out})
  endforeach()
endfunction()
cglab_embed_texts(cglab_common common)
cglab_embed_texts(cglab_chapters chapters)

add_executable(cglab common/app/main.cpp)
target_link_libraries(cglab PRIVATE cglab_chapters cglab_common)

# The speed baseline of `cglab bench speed`: no CG Lab code, only glad, GLFW, EGL and GLM (EGL builds only).
if(CGLAB_HEADLESS STREQUAL "egl")
  add_executable(cglab-bare-loop tools/bare_loop.cpp)
  target_link_libraries(cglab-bare-loop PRIVATE glad PkgConfig::DEPS glm::glm)
  target_compile_definitions(cglab-bare-loop PRIVATE GLFW_INCLUDE_NONE)
  add_dependencies(cglab cglab-bare-loop)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
