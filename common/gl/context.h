// OpenGL contexts: EGL surfaceless for headless work (no X, no GLFW), GLFW for windows. Both make the best
// GL tier's context (common/gl/tier.h), load the same entry points through glad, and draw into a
// framework-owned Framebuffer.
#pragma once

#include <string>

namespace cglab::gl {

// Whether a debug context is asked for: CGLAB_GL_DEBUG=1 (`--debug`; the tests set it). Only then are GL
// errors reported through KHR_debug: a debug context with synchronous output costs about 1 ms a frame.
bool debugRequested();

// Headless context on EGL's Mesa surfaceless platform, of the first tier of gl::tiersToTry() EGL makes.
// Throws std::runtime_error with the fix (install Mesa's EGL) when EGL is missing, and with what the machine
// offers when no tier's context can be made.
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
