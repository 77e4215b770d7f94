#include "common/gl/glfw_context.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/gl/tier.h"
#include "common/i18n/text.h"

#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#include <emscripten/html5_webgl.h>
#endif

namespace cglab::gl {

namespace {
#ifdef __EMSCRIPTEN__
// Emscripten's libGL, called directly: an entry point with a 64-bit argument is split into two 32-bit halves
// on its way to JavaScript, so a pointer to it has another signature than OpenGL ES's prototype, and a call
// through glad's pointer traps ("function signature mismatch"). These two go through C functions of the
// prototype's signature instead.
extern "C" unsigned glClientWaitSync(void* sync, unsigned flags, unsigned long long timeout);
extern "C" void glWaitSync(void* sync, unsigned flags, unsigned long long timeout);
unsigned clientWaitSync(void* sync, unsigned flags, unsigned long long timeout) { return glClientWaitSync(sync, flags, timeout); }
void waitSync(void* sync, unsigned flags, unsigned long long timeout) { glWaitSync(sync, flags, timeout); }
// Emscripten's glfwGetProcAddress drops a name's vendor suffix and looks in WebGL 1's table first, so that
// glGenQueries would come back as EXT_disjoint_timer_query's glGenQueriesEXT: the exact name instead, WebGL 2's
// where WebGL 1 has none.
void* entryPoint(const char* name) {
  if (std::strcmp(name, "glClientWaitSync") == 0) return reinterpret_cast<void*>(clientWaitSync);
  if (std::strcmp(name, "glWaitSync") == 0) return reinterpret_cast<void*>(waitSync);
  return emscripten_webgl_get_proc_address(name);
}
#else
void* entryPoint(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }
#endif
}  // namespace

GLFWwindow* openContextWindow(int width, int height, const char* title, bool visible, bool debug, std::string& tried) {
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  glfwWindowHint(GLFW_VISIBLE, visible);
  // a shown window as large as it looks at 96 dpi (on Windows and X11 its pixels grow with the screen's
  // content scale; macOS counts in points anyway); a hidden one is exactly the size asked for
#ifndef __EMSCRIPTEN__
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, visible);
#endif
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug);  // measured: +1 ms a frame
  for (Tier t : tiersToTry()) {  // the best first
    const ContextVersion v = contextVersion(t);
    glfwWindowHint(GLFW_CLIENT_API, v.es ? GLFW_OPENGL_ES_API : GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, v.major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, v.minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, v.es ? GLFW_OPENGL_ANY_PROFILE : GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, !v.es);  // macOS makes a core context only so
    if (GLFWwindow* win = glfwCreateWindow(width, height, title, nullptr, nullptr)) {
      glfwMakeContextCurrent(win);
      if (!loadContext(t, reinterpret_cast<GetProc>(entryPoint)))
        throw std::runtime_error(trf("the %s GLFW context's entry points did not load", tierName(t)));
      return win;
    }
    tried += (tried.empty() ? "" : ", ") + std::string(tierName(t));
  }
  return nullptr;
}

float contentScale(GLFWwindow* window) {
#ifdef __EMSCRIPTEN__
  (void)window;
  const float scale = float(emscripten_get_device_pixel_ratio());
#else
  float scale = 1, vertical = 1;
  glfwGetWindowContentScale(window, &scale, &vertical);
#endif
  // a platform that reports none: unscaled; a page zoomed to its ends (25 %, 500 %): text from 8 to 64 pixels
  return std::isfinite(scale) && scale > 0 ? std::clamp(scale, 0.5f, 4.0f) : 1.0f;
}

}  // namespace cglab::gl
