// The headless context of the commands: EGL surfaceless (no X, no GLFW) on Linux, or a hidden GLFW window where
// there is no EGL (macOS, Windows: CMake's -DCGLAB_HEADLESS=glfw). The lesson runtime never makes one: it draws
// in its window (docs/architecture.md, "Two libraries").
#pragma once

#include <memory>

#include "common/gl/context.h"

namespace cglab::gl {

// A headless context of the first tier of gl::tiersToTry() the machine makes: on EGL's Mesa surfaceless
// platform (common/commands/egl_context.cpp), or in a hidden GLFW window (common/commands/headless_context.cpp) where the build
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

}  // namespace cglab::gl
