#include "common/commands/headless_context.h"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "common/gl/glfw_context.h"
#include "common/i18n/text.h"

namespace cglab::gl {

namespace {

// Headless in a hidden 1x1 window: the framework draws into framebuffers of its own, never into the window's.
class GlfwContext final : public HeadlessContext::Backend {
 public:
  explicit GlfwContext(bool debug) {
    if (!glfwInit())
      throw std::runtime_error(tr("headless OpenGL (GLFW): GLFW found no display; set DISPLAY or run under xvfb-run "
                                  "(on Linux, the EGL build draws without one)"));
    std::string tried;
    window_ = openContextWindow(1, 1, "CG Lab (headless)", false, debug, tried);
    if (!window_)
      throw std::runtime_error(trf("headless OpenGL (GLFW): no %s context here; CG Lab needs GL 4.5 core, GL 4.1 core or "
                                   "OpenGL ES 3.0",
                                   tried.c_str()));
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
