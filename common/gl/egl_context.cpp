#include <glad/egl.h>

#include <stdexcept>
#include <string>

#include "common/gl/context.h"
#include "common/gl/gl.h"

namespace cglab::gl {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("headless OpenGL: " + what +
                           "; install Mesa's EGL and llvmpipe (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)");
}
}  // namespace

HeadlessContext::HeadlessContext(bool debug) {
  if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) fail("libEGL could not be loaded");
  EGLDisplay dpy = EGL_NO_DISPLAY;
  if (GLAD_EGL_MESA_platform_surfaceless && GLAD_EGL_EXT_platform_base)  // client extensions, before any display
    dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY) fail("EGL_MESA_platform_surfaceless is not available");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) fail("eglInitialize failed");
  gladLoaderLoadEGL(dpy);  // now the display's extensions are known
  if (!GLAD_EGL_KHR_surfaceless_context) fail("EGL_KHR_surfaceless_context is missing");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
  const EGLint cfgAttribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg = nullptr;
  EGLint count = 0;
  EGLConfig* cfgp = eglChooseConfig(dpy, cfgAttribs, &cfg, 1, &count) && count > 0 ? &cfg : nullptr;
  const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, cfgp ? cfg : EGLConfig(nullptr), EGL_NO_CONTEXT, ctxAttribs);
  if (ctx == EGL_NO_CONTEXT) fail("no OpenGL 4.5 core context");
  display_ = dpy, context_ = ctx;
  makeCurrent();
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress))) fail("GL entry points did not load");
  if (debug) installDebugOutput();
}

HeadlessContext::~HeadlessContext() {
  auto dpy = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, static_cast<EGLContext>(context_));
  eglTerminate(dpy);
}

void HeadlessContext::makeCurrent() {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_)))
    fail("eglMakeCurrent failed");
}

}  // namespace cglab::gl
