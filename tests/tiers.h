// Mesa standing in for the GL tiers we cannot have here (docs/architecture.md, "GL tiers"): the environment
// that makes each one, for a child process. A Mac's GL 4.1 core, without the extensions a Mac does not have
// (storage buffers, atomic counters, image load/store, compute, clip control, texture views, buffer storage;
// Mesa 22.3 cannot take away direct state access, multi-bind or KHR_debug, which the loader of
// common/gl/gl.h does not hold anyway), and WebGL2's OpenGL ES 3.0. Under these 4.5 is not to be had, so the
// tier drawn is the one asked for and not a newer context.
#pragma once

#include <map>
#include <string>

namespace cglab::test {

inline const std::map<std::string, std::string>& tierEnvironment() {
  static const std::map<std::string, std::string> env = {
      {"4.5", ""},
      {"4.1", "MESA_GL_VERSION_OVERRIDE=4.1 MESA_GLSL_VERSION_OVERRIDE=410 MESA_EXTENSION_OVERRIDE='"
              "-GL_ARB_shader_storage_buffer_object -GL_ARB_shader_atomic_counters -GL_ARB_shader_image_load_store "
              "-GL_ARB_compute_shader -GL_ARB_clip_control -GL_ARB_texture_view -GL_ARB_buffer_storage'"},
      {"es3.0", "MESA_GLES_VERSION_OVERRIDE=3.0"},
  };
  return env;
}

}  // namespace cglab::test
