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
if(CGLAB_FUZZ)  # coverage for the fuzzers in every object they link (the parsers live in cglab_lesson and cglab_commands)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The browser build (`cglab web`, docs/web.md): the lesson runtime and the steps alone, compiled by Debian's
# Emscripten for WebGL2; its dependencies come from Debian's sources and headers (cmake/web.cmake).
if(EMSCRIPTEN)
  include(cmake/web.cmake)
else()
  # Headless rendering: egl (EGL's surfaceless platform, Linux; the default) or glfw (a hidden GLFW window, where
  # there is no EGL: macOS, Windows). The glfw path is in every build (CGLAB_HEADLESS=glfw in the environment
  # picks it, as its tests do); -DCGLAB_HEADLESS=glfw builds without EGL and GLX (docs/architecture.md).
  set(CGLAB_HEADLESS egl CACHE STRING "headless rendering: egl (Linux) or glfw (macOS, Windows)")
  set_property(CACHE CGLAB_HEADLESS PROPERTY STRINGS egl glfw)
  find_package(PkgConfig REQUIRED)
  # Two sets of system libraries (docs/architecture.md, "Two libraries"): the lesson runtime's (GLFW, Dear ImGui,
  # GLX for the window's partial presentation where there is one) and the commands' (OpenImageIO, EGL).
  if(CGLAB_HEADLESS STREQUAL "egl")
    pkg_check_modules(LESSON_DEPS REQUIRED IMPORTED_TARGET glfw3 glx imgui)
    pkg_check_modules(COMMAND_DEPS REQUIRED IMPORTED_TARGET egl OpenImageIO)
    set(CGLAB_GLX 1)
  elseif(CGLAB_HEADLESS STREQUAL "glfw")
    pkg_check_modules(GLX IMPORTED_TARGET glx)  # where there is one: the window's partial presentation
    set(CGLAB_GLX ${GLX_FOUND})
    if(GLX_FOUND)
      pkg_check_modules(LESSON_DEPS REQUIRED IMPORTED_TARGET glfw3 glx imgui)
    else()
      pkg_check_modules(LESSON_DEPS REQUIRED IMPORTED_TARGET glfw3 imgui)
    endif()
    pkg_check_modules(COMMAND_DEPS REQUIRED IMPORTED_TARGET OpenImageIO)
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
  # the lesson runtime's libraries, as the browser build has them too (cmake/web.cmake)
  add_library(lesson_deps INTERFACE)
  target_link_libraries(lesson_deps INTERFACE PkgConfig::LESSON_DEPS glm::glm nlohmann_json::nlohmann_json
                        tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF ZLIB::ZLIB)
endif()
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
add_library(glad STATIC ${GLAD_DIR}/src/gl.c)  # the GL loader: the lesson runtime's
target_include_directories(glad PUBLIC ${GLAD_DIR}/include)
target_link_libraries(glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(NOT EMSCRIPTEN)
  add_library(glad_egl STATIC ${GLAD_DIR}/src/egl.c)  # EGL's: the headless commands' alone
  target_link_libraries(glad_egl PUBLIC glad)
  set_target_properties(glad_egl PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# Two libraries (docs/architecture.md, "Two libraries"). The lesson runtime: the step contract, the render path,
# the window and its panel, parameters, scene, text, images through a codec its program installs, assets, GL;
# neither OpenImageIO nor EGL nor a child process. The commands stand on it: the CLI, headless renders, export,
# figures, slides, grading, benches, tools, and the OpenImageIO codec. Each folder of common/ belongs to one,
# os/ alone splitting (its child processes are the commands'). OBJECT libraries: steps, benchmarks, catalogues
# and the codec register themselves through static objects, which an archive would drop.
set(LESSON_FOLDERS lesson gl ui params scene i18n image assets measure os)
set(COMMANDS_FOLDERS commands grade bench)
set(LESSON_SOURCES)
foreach(folder ${LESSON_FOLDERS})
  file(GLOB sources CONFIGURE_DEPENDS common/${folder}/*.cpp)
  list(APPEND LESSON_SOURCES ${sources})
endforeach()
list(FILTER LESSON_SOURCES EXCLUDE REGEX "common/os/process\\.cpp$")
set(COMMAND_SOURCES ${CMAKE_SOURCE_DIR}/common/os/process.cpp)
foreach(folder ${COMMANDS_FOLDERS})
  file(GLOB sources CONFIGURE_DEPENDS common/${folder}/*.cpp)
  list(APPEND COMMAND_SOURCES ${sources})
endforeach()
list(FILTER COMMAND_SOURCES EXCLUDE REGEX "common/commands/main\\.cpp$")
if(NOT CGLAB_HEADLESS STREQUAL "egl")
  list(FILTER COMMAND_SOURCES EXCLUDE REGEX "common/commands/egl_context\\.cpp$")
endif()

add_library(cglab_lesson OBJECT ${LESSON_SOURCES})
target_include_directories(cglab_lesson PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(cglab_lesson PUBLIC glad lesson_deps)
if(NOT CGLAB_RUNTIME_SOURCE_DIR)  # where the runtime reads shaders/ and assets/manifest (the browser's: cmake/web.cmake)
  set(CGLAB_RUNTIME_SOURCE_DIR ${CMAKE_SOURCE_DIR})
endif()
target_compile_definitions(cglab_lesson PUBLIC
  CGLAB_SOURCE_DIR="${CGLAB_RUNTIME_SOURCE_DIR}"
  CGLAB_VERSION="${PROJECT_VERSION}"
  CGLAB_BUILD_DIR="${CMAKE_BINARY_DIR}"
  GLFW_INCLUDE_NONE GLM_FORCE_CXX17
  CGLAB_EGL=$<BOOL:$<STREQUAL:${CGLAB_HEADLESS},egl>> CGLAB_GLX=$<BOOL:${CGLAB_GLX}>)

# A chapter's steps belong to the lesson runtime; its benchmarks (files named *_bench.cpp) to the commands.
file(GLOB_RECURSE CHAPTER_SOURCES CONFIGURE_DEPENDS chapters/*.cpp)
set(STEP_SOURCES ${CHAPTER_SOURCES})
list(FILTER STEP_SOURCES EXCLUDE REGEX "_bench\\.cpp$")
set(BENCH_SOURCES ${CHAPTER_SOURCES})
list(FILTER BENCH_SOURCES INCLUDE REGEX "_bench\\.cpp$")
add_library(cglab_steps OBJECT ${STEP_SOURCES})
target_link_libraries(cglab_steps PUBLIC cglab_lesson)

# The text catalogues (docs/architecture.md, "Languages"), compiled in: each folder's text.toml becomes a
# registration in the library of that folder.
function(cglab_embed_texts target)
  foreach(file ${ARGN})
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
function(cglab_embed_folder_texts library)
  string(TOUPPER ${library} LIBRARY)
  foreach(folder ${${LIBRARY}_FOLDERS})
    file(GLOB catalogue CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/common/${folder}/text.toml)
    cglab_embed_texts(cglab_${library} ${catalogue})
  endforeach()
endfunction()
cglab_embed_folder_texts(lesson)
file(GLOB_RECURSE catalogues CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/chapters/*/text.toml)
cglab_embed_texts(cglab_steps ${catalogues})

if(EMSCRIPTEN)  # the browser's program: the page's loop around the window (common/web/), no commands
  cglab_web_program()
  return()
endif()

add_library(cglab_commands OBJECT ${COMMAND_SOURCES})
target_link_libraries(cglab_commands PUBLIC cglab_lesson PkgConfig::COMMAND_DEPS CLI11::CLI11)
if(CGLAB_HEADLESS STREQUAL "egl")
  target_link_libraries(cglab_commands PUBLIC glad_egl)
endif()

add_library(cglab_benches OBJECT ${BENCH_SOURCES})
target_link_libraries(cglab_benches PUBLIC cglab_steps cglab_commands)
cglab_embed_folder_texts(commands)

add_executable(cglab common/commands/main.cpp)
target_link_libraries(cglab PRIVATE cglab_benches cglab_steps cglab_commands cglab_lesson)

# The speed baseline of `cglab bench speed`: no CG Lab code, only glad, GLFW, EGL and GLM (EGL builds only).
if(CGLAB_HEADLESS STREQUAL "egl")
  add_executable(cglab-bare-loop tools/bare_loop.cpp)
  target_link_libraries(cglab-bare-loop PRIVATE glad_egl PkgConfig::LESSON_DEPS PkgConfig::COMMAND_DEPS glm::glm)
  target_compile_definitions(cglab-bare-loop PRIVATE GLFW_INCLUDE_NONE)
  add_dependencies(cglab cglab-bare-loop)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
