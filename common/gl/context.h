// OpenGL contexts: EGL surfaceless for headless work (no X, no GLFW), GLFW for windows. Both make the best
// GL tier's context (common/gl/tier.h), load the same entry points through glad, and draw into a
// framework-owned Framebuffer. Where there is no EGL (macOS, Windows: CMake's -DCGLAB_HEADLESS=glfw), headless
// work draws into a hidden GLFW window instead.
#pragma once

#include <memory>
#include <string>

namespace cglab::gl {

// Whether a debug context is asked for: CGLAB_GL_DEBUG=1 (`--debug`; the tests set it). Only then are GL
// errors reported through KHR_debug: a debug context with synchronous output costs about 1 ms a frame.
bool debugRequested();

// A headless context of the first tier of gl::tiersToTry() the machine makes: on EGL's Mesa surfaceless
// platform (common/gl/egl_context.cpp), or in a hidden GLFW window (common/gl/glfw_context.cpp) where the build
// has no EGL or CGLAB_HEADLESS=glfw asks for it. Throws std::runtime_error with the fix when the platform is
// missing, and with what the machine offers when no tier's context can be made.
class HeadlessContext {
 public:
  explicit HeadlessContext(bool debug = debugRequested());
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  void makeCurrent();
  const char* backendName() const { return backend_->name(); }  // "EGL" or "GLFW"

  struct Backend {
    virtual ~Backend() = default;
    virtual void makeCurrent() = 0;
    virtual const char* name() const = 0;
  };

 private:
  std::unique_ptr<Backend> backend_;
};
std::unique_ptr<HeadlessContext::Backend> eglContext(bool debug);   // in builds with EGL (CGLAB_HEADLESS=egl)
std::unique_ptr<HeadlessContext::Backend> glfwContext(bool debug);  // in every build

// "renderer string (GL version)" of the current context, for metadata and bench tables.
std::string rendererString();

// Routes KHR_debug messages of the current context: errors are counted and kept for tests.
void installDebugOutput();
int debugErrorCount();
std::string lastDebugError();

}  // namespace cglab::gl
