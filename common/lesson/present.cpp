#include "common/lesson/present.h"

#if CGLAB_GLX
#include <GL/glx.h>  // this file alone: GLX's GL/gl.h must not meet glad's
#include <GL/glxext.h>
#endif
#include <GLFW/glfw3.h>

#include <chrono>
#include <thread>

namespace cglab {

Presenter::Presenter(GLFWwindow* window, bool vsync) : window_(window) {
  // GLFW looks in the context-creation API's extensions too: false where that is not GLX (Wayland, EGL); a
  // build without GLX (macOS, Windows) always presents the whole window
#if CGLAB_GLX
  if (glfwExtensionSupported("GLX_MESA_copy_sub_buffer")) {
    copySubBuffer_ = glfwGetProcAddress("glXCopySubBufferMESA");
    display_ = glXGetCurrentDisplay(), drawable_ = glXGetCurrentDrawable();
  }
#endif
  const GLFWvidmode* mode = vsync && glfwGetPrimaryMonitor() ? glfwGetVideoMode(glfwGetPrimaryMonitor()) : nullptr;
  if (vsync) period_ = 1.0 / (mode && mode->refreshRate > 0 ? mode->refreshRate : 60);
}

void Presenter::presentScene(int width, int height) {
  // a swap with interval 1 waits for the next refresh; the copy does not, so it waits here for as long
  if (const double wait = lastPresent_ + period_ - glfwGetTime(); wait > 0)
    std::this_thread::sleep_for(std::chrono::duration<double>(wait));
#if CGLAB_GLX
  reinterpret_cast<PFNGLXCOPYSUBBUFFERMESAPROC>(copySubBuffer_)(static_cast<Display*>(display_), drawable_, 0, 0, width,
                                                                height);
#endif
  lastPresent_ = glfwGetTime();
}

void Presenter::presentWhole(bool panel) {
  glfwSwapBuffers(window_);
  panelShown_ = panel;
  lastPresent_ = glfwGetTime();
}

}  // namespace cglab
