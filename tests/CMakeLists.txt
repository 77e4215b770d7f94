include(GoogleTest)

# Mesa standing in for the GL tiers we cannot have here (docs/architecture.md, "GL tiers"): a Mac's GL 4.1
# core without the extensions a Mac lacks (storage buffers, atomic counters, image load/store, compute, clip
# control, texture views, buffer storage; Mesa 22.3 cannot take away direct state access, multi-bind or
# KHR_debug, which the loader of common/gl/gl.h does not hold anyway), and WebGL2's OpenGL ES 3.0. Under
# these 4.5 is not to be had, so the tier drawn is the one asked for and not a newer context.
set(mac_lacks GL_ARB_shader_storage_buffer_object GL_ARB_shader_atomic_counters GL_ARB_shader_image_load_store
    GL_ARB_compute_shader GL_ARB_clip_control GL_ARB_texture_view GL_ARB_buffer_storage)
list(TRANSFORM mac_lacks PREPEND "-")
list(JOIN mac_lacks " " mac_lacks)
set(tier_env_gl41 MESA_GL_VERSION_OVERRIDE=4.1 MESA_GLSL_VERSION_OVERRIDE=410 "MESA_EXTENSION_OVERRIDE=${mac_lacks}")
set(tier_env_es30 MESA_GLES_VERSION_OVERRIDE=3.0)

# Tests find the binary, their scratch folder and the tiers' environments (tests/tiers.h) through these.
set(TEST_DEFS CGLAB_BINARY="$<TARGET_FILE:cglab>" CGLAB_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp"
    CGLAB_TIER_ENV_GL41="MESA_GL_VERSION_OVERRIDE=4.1 MESA_GLSL_VERSION_OVERRIDE=410 MESA_EXTENSION_OVERRIDE='${mac_lacks}'"
    CGLAB_TIER_ENV_ES30="MESA_GLES_VERSION_OVERRIDE=3.0"
    CGLAB_LESSON_BINARY="$<TARGET_FILE:lesson_window>" CGLAB_OBJECT_LISTS="${CMAKE_BINARY_DIR}/objects")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)

# The lesson runtime alone (docs/architecture.md, "Two libraries"): the window linked from cglab_lesson and the
# steps, none of the commands, as the browser build links them; and each library's object files, for the test
# of what they use (tests/ui/lesson_alone_test.cpp).
add_executable(lesson_window lesson/lesson_window.cpp)
target_link_libraries(lesson_window PRIVATE cglab_steps cglab_lesson)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/objects/lesson.txt
     CONTENT "$<JOIN:$<TARGET_OBJECTS:cglab_lesson>,\n>\n$<JOIN:$<TARGET_OBJECTS:cglab_steps>,\n>\n")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/objects/commands.txt CONTENT "$<JOIN:$<TARGET_OBJECTS:cglab_commands>,\n>\n")

# One test binary per folder; every *_test.cpp in it belongs to it. Its tests carry `label`.
function(cglab_test_binary folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  add_executable(${folder}_tests ${sources})
  target_link_libraries(${folder}_tests PRIVATE cglab_benches cglab_steps cglab_commands cglab_lesson GTest::gtest_main)
  target_compile_definitions(${folder}_tests PRIVATE ${TEST_DEFS})
  add_dependencies(${folder}_tests cglab lesson_window)  # cli and ui tests run the binaries
  # every test runs with a debug context, so that GL errors are counted (debugErrorCount), and in English
  # whatever the locale (the tests that check Chinese choose it). (One variable a property: gtest_discover_tests
  # splits a list into words. The window tests give each window CGLAB_STATE=off themselves.)
  gtest_discover_tests(${folder}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} ENVIRONMENT CGLAB_GL_DEBUG=1
                       ENVIRONMENT_MODIFICATION CGLAB_LANG=set:en)
endfunction()
foreach(kind unit render cli ui)
  cglab_test_binary(${kind} ${kind})
endforeach()
# The render and ui suites once more on each of the other tiers (label tiers), each binary whole in one
# CTest test, with CGLAB_GL asking for the tier (so children the ui tests start draw on it too). Left out
# there, each for its reason: on ES 3.0 the one render test that is about tessellation alone (the tessellated
# variant is refused there; the loops over both variants check that refusal, HeightMapping's drawnHere); in
# ui, Window.MeasuresOnEveryGlTier, which makes each tier itself.
foreach(tier gl41 es30)
  set(option 4.1)
  set(render_filter *)
  if(tier STREQUAL es30)
    set(option es3.0)
    set(render_filter -HeightMapping.TessellationFixesTheCoarseMeshLimit)
  endif()
  foreach(kind render ui)
    set(filter ${render_filter})
    if(kind STREQUAL ui)
      set(filter -Window.MeasuresOnEveryGlTier)
    endif()
    # a scratch root of its own (tests/support.h, tmpRoot): the suite runs beside the same tests on GL 4.5
    add_test(NAME ${kind}.on.${option} COMMAND ${kind}_tests --gtest_filter=${filter})
    set_tests_properties(${kind}.on.${option} PROPERTIES LABELS tiers TIMEOUT 1200
                         ENVIRONMENT "${tier_env_${tier}};CGLAB_GL=${option};CGLAB_GL_DEBUG=1;CGLAB_LANG=en;CGLAB_STATE=off;CGLAB_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp/on.${option}")
  endforeach()
endforeach()

# The headless path of builds without EGL (macOS, Windows; -DCGLAB_HEADLESS=glfw): the render suite drawn
# through a hidden GLFW window (CGLAB_HEADLESS=glfw picks it in this build) under Xvfb, label tiers.
add_test(NAME render.on.glfw COMMAND xvfb-run -a -s "-screen 0 1280x720x24" $<TARGET_FILE:render_tests>)
set_tests_properties(render.on.glfw PROPERTIES LABELS tiers TIMEOUT 1200
                     ENVIRONMENT "CGLAB_HEADLESS=glfw;CGLAB_GL_DEBUG=1;CGLAB_LANG=en;CGLAB_STATE=off")

# The course in the browser (label web, docs/web.md): web.site builds the site with `cglab web` (Emscripten,
# some minutes the first time), and every test of web_tests opens it in headless Chromium; without the site
# they fail (a required fixture that failed fails its tests).
file(GLOB web_sources CONFIGURE_DEPENDS web/*_test.cpp)
add_executable(web_tests ${web_sources})
target_link_libraries(web_tests PRIVATE cglab_benches cglab_steps cglab_commands cglab_lesson GTest::gtest_main)
target_compile_definitions(web_tests PRIVATE ${TEST_DEFS})
add_dependencies(web_tests cglab)
add_test(NAME web.site COMMAND cglab web -o ${CMAKE_BINARY_DIR}/test-tmp/web-site)
set_tests_properties(web.site PROPERTIES LABELS web TIMEOUT 1800 FIXTURES_SETUP web_site)
gtest_discover_tests(web_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS web FIXTURES_REQUIRED web_site TIMEOUT 600
                     ENVIRONMENT_MODIFICATION CGLAB_LANG=set:en)

# The allocation count replaces operator new and delete for its whole binary: one of its own, so that the
# other render tests keep the sanitizer's allocator and its checks. Render tests all the same.
cglab_test_binary(allocation render)

# The mutation check (tests/mutation/): each step's render tests against that step's wrong shaders, one CTest
# test a step (label mutation), run by ctest -j2 beside the rest. Not under the sanitizers: what it checks is
# the tests' power, which a sanitized build does not change, at 2-3x the time.
add_executable(mutation_check mutation/mutation_check.cpp)
target_link_libraries(mutation_check PRIVATE cglab_commands cglab_lesson)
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
