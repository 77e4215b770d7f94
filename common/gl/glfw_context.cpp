#include "common/gl/glfw_context.h"

#include <GLFW/glfw3.h>

#include <stdexcept>

#include "common/gl/tier.h"
#include "common/i18n/text.h"

namespace cglab::gl {

GLFWwindow* openContextWindow(int width, int height, const char* title, bool visible, bool debug, std::string& tried) {
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  glfwWindowHint(GLFW_VISIBLE, visible);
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
      if (!loadContext(t, reinterpret_cast<GetProc>(glfwGetProcAddress)))
        throw std::runtime_error(trf("the %s GLFW context's entry points did not load", tierName(t)));
      return win;
    }
    tried += (tried.empty() ? "" : ", ") + std::string(tierName(t));
  }
  return nullptr;
}

}  // namespace cglab::gl
