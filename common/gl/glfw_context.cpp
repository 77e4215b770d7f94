#include "common/gl/glfw_context.h"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <stdexcept>

#include "common/gl/context.h"
#include "common/gl/tier.h"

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
        throw std::runtime_error(std::string("the ") + tierName(t) + " GLFW context's entry points did not load");
      return win;
    }
    tried += (tried.empty() ? "" : ", ") + std::string(tierName(t));
  }
  return nullptr;
}

namespace {

// Headless in a hidden 1x1 window: the framework draws into framebuffers of its own, never into the window's.
class GlfwContext final : public HeadlessContext::Backend {
 public:
  explicit GlfwContext(bool debug) {
    if (!glfwInit())
      throw std::runtime_error("headless OpenGL (GLFW): GLFW found no display; set DISPLAY or run under xvfb-run "
                               "(on Linux, the EGL build draws without one)");
    std::string tried;
    window_ = openContextWindow(1, 1, "CG Lab (headless)", false, debug, tried);
    if (!window_)
      throw std::runtime_error("headless OpenGL (GLFW): no " + tried +
                               " context here; CG Lab needs GL 4.5 core, GL 4.1 core or OpenGL ES 3.0");
    if (debug) installDebugOutput();
  }
  ~GlfwContext() override { glfwDestroyWindow(window_); }  // GLFW itself stays: a window may still use it
  void makeCurrent() override { glfwMakeContextCurrent(window_); }
  const char* name() const override { return "GLFW"; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<HeadlessContext::Backend> glfwContext(bool debug) { return std::make_unique<GlfwContext>(debug); }

// EGL where the build has it, unless CGLAB_HEADLESS=glfw asks for the GLFW path (its tests, on Linux).
HeadlessContext::HeadlessContext(bool debug) {
#if CGLAB_EGL
  const char* asked = std::getenv("CGLAB_HEADLESS");
  if (!(asked && std::string(asked) == "glfw")) {
    backend_ = eglContext(debug);
    return;
  }
#endif
  backend_ = glfwContext(debug);
}

HeadlessContext::~HeadlessContext() = default;

void HeadlessContext::makeCurrent() { backend_->makeCurrent(); }

}  // namespace cglab::gl
