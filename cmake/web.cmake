# The browser build's dependencies (`cglab web`, docs/web.md), for Debian's Emscripten (3.1.6), which brings
# GLFW 3 and WebGL2 itself. The rest is Debian's too: Dear ImGui 1.86 and zlib from their source packages
# (`apt-get source`, which ./cglab runs into build/web-sources), and the header-only libraries of /usr/include
# seen through links, so that the host's C library headers stay out of the compile.
set(CGLAB_WEB_SOURCES "" CACHE PATH "Debian's source packages of imgui and zlib (./cglab fetches them into build/web-sources)")
file(GLOB imgui_dir LIST_DIRECTORIES true "${CGLAB_WEB_SOURCES}/imgui-1.86*")
file(GLOB zlib_dir LIST_DIRECTORIES true "${CGLAB_WEB_SOURCES}/zlib-*")
list(FILTER zlib_dir EXCLUDE REGEX "\\.(tar\\..*|dsc)$")
list(FILTER imgui_dir EXCLUDE REGEX "\\.(tar\\..*|dsc)$")
if(NOT imgui_dir OR NOT zlib_dir)
  message(FATAL_ERROR "the browser build needs Debian's imgui and zlib sources in CGLAB_WEB_SOURCES (${CGLAB_WEB_SOURCES}); "
                      "run ./cglab, which fetches them with apt-get source")
endif()

set(host_headers ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${host_headers})
foreach(header glm nlohmann toml++ stb tiny_obj_loader.h tiny_gltf.h)
  if(NOT EXISTS /usr/include/${header})
    message(FATAL_ERROR "/usr/include/${header} is missing: run ./cglab, which installs Debian's -dev packages")
  endif()
  file(CREATE_LINK /usr/include/${header} ${host_headers}/${header} SYMBOLIC)
endforeach()

add_compile_options(-fexceptions)  # the runtime's errors are exceptions (InputError)
add_link_options(-fexceptions)

# Dear ImGui as Debian builds it: its font atlas through Debian's stb (rect_pack, truetype), compiled in
# common/web/third_party.cpp; the OpenGL 3 backend for OpenGL ES 3.0 (WebGL2)
add_library(web_imgui STATIC ${imgui_dir}/imgui.cpp ${imgui_dir}/imgui_draw.cpp ${imgui_dir}/imgui_tables.cpp
            ${imgui_dir}/imgui_widgets.cpp ${imgui_dir}/backends/imgui_impl_glfw.cpp
            ${imgui_dir}/backends/imgui_impl_opengl3.cpp)
target_include_directories(web_imgui SYSTEM PUBLIC ${imgui_dir} ${host_headers})
target_compile_definitions(web_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3
  IMGUI_DISABLE_STB_RECT_PACK_IMPLEMENTATION "IMGUI_STB_RECT_PACK_FILENAME=<stb/stb_rect_pack.h>"
  IMGUI_DISABLE_STB_TRUETYPE_IMPLEMENTATION "IMGUI_STB_TRUETYPE_FILENAME=<stb/stb_truetype.h>")
target_compile_options(web_imgui PRIVATE -w)

# zlib's inflate (the DEM's .npz) and deflate (PNGs the browser writes: common/web/image_codec.cpp)
set(zlib_sources)
foreach(file adler32 crc32 deflate inffast inflate inftrees trees zutil compress uncompr)
  list(APPEND zlib_sources ${zlib_dir}/${file}.c)
endforeach()
add_library(web_zlib STATIC ${zlib_sources})
target_include_directories(web_zlib SYSTEM PUBLIC ${zlib_dir})
target_compile_options(web_zlib PRIVATE -w)

add_library(lesson_deps INTERFACE)
target_include_directories(lesson_deps SYSTEM INTERFACE ${host_headers})
target_link_libraries(lesson_deps INTERFACE web_imgui web_zlib)

# The files the runtime reads at its CGLAB_SOURCE_DIR: the site's package holds them at /cglab (`cglab web`)
set(CGLAB_RUNTIME_SOURCE_DIR /cglab)

# The page's program: cglab.js and cglab.wasm, loaded by common/web/index.html with the package of shaders and
# assets that `cglab web` writes beside them (cglab-data.js, cglab.data).
function(cglab_web_program)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/common/web/*.cpp)
  add_executable(cglab_web ${sources})
  target_link_libraries(cglab_web PRIVATE cglab_steps cglab_lesson)
  set_target_properties(cglab_web PROPERTIES OUTPUT_NAME cglab SUFFIX .js)
  target_link_options(cglab_web PRIVATE -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
    -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1 -sENVIRONMENT=web -sEXIT_RUNTIME=0
    --profiling-funcs  # function names in a stack trace (a student's report of a crash names the code)
    "-sEXPORTED_FUNCTIONS=_main,_free,_malloc"
    "-sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,FS,getValue,HEAPU8")
  # Debian's tinygltf includes stb's headers by their bare names
  set_source_files_properties(${CMAKE_SOURCE_DIR}/common/web/third_party.cpp PROPERTIES
    INCLUDE_DIRECTORIES ${host_headers}/stb COMPILE_OPTIONS -w)
endfunction()
