// OpenGL contexts: EGL surfaceless for headless work (no X, no GLFW), GLFW for windows. Both load the same
// GL 4.5 core entry points through glad, and both draw into a framework-owned Framebuffer.
#pragma once

#include <string>

namespace cglab::gl {

// Whether a debug context is asked for: CGLAB_GL_DEBUG=1 (`--debug`; the tests set it). Only then are GL
// errors reported through KHR_debug: a debug context with synchronous output costs about 1 ms a frame.
bool debugRequested();

// Headless GL 4.5 core context on EGL's Mesa surfaceless platform. Throws std::runtime_error with the
// fix (install Mesa's EGL) if no such context can be made.
class HeadlessContext {
 public:
  explicit HeadlessContext(bool debug = debugRequested());
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  void makeCurrent();

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

// "renderer string (GL version)" of the current context, for metadata and bench tables.
std::string rendererString();

// Routes KHR_debug messages of the current context: errors are counted and kept for tests.
void installDebugOutput();
int debugErrorCount();
std::string lastDebugError();

}  // namespace cglab::gl
