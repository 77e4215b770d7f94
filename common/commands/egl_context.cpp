#include <glad/egl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "common/commands/headless_context.h"
#include "common/gl/gl.h"
#include "common/gl/tier.h"
#include "common/i18n/text.h"
#include "common/os/process.h"

namespace cglab::gl {

namespace {
// EGL itself missing: the fix where it applies (Debian, CI), elsewhere what is missing. `what` is translated.
[[noreturn]] void fail(const std::string& what) {
  const bool apt = !findExecutable("apt-get").empty();
  throw std::runtime_error(
      apt ? trf("headless OpenGL: %s; install Mesa's EGL and llvmpipe (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)",
                what.c_str())
          : trf("headless OpenGL: %s; CG Lab draws headless through EGL's surfaceless platform (Mesa)", what.c_str()));
}

// The context of `tier` on the display, or EGL_NO_CONTEXT.
EGLContext createContext(EGLDisplay dpy, Tier tier, bool debug) {
  const bool es = contextVersion(tier).es;
  if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) return EGL_NO_CONTEXT;
  const EGLint cfgAttribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg = nullptr;
  EGLint count = 0;
  const bool haveCfg = eglChooseConfig(dpy, cfgAttribs, &cfg, 1, &count) && count > 0;
  const ContextVersion v = contextVersion(tier);
  std::vector<EGLint> attribs = {EGL_CONTEXT_MAJOR_VERSION, v.major, EGL_CONTEXT_MINOR_VERSION, v.minor,
                                 EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE};
  if (!es) attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT});
  attribs.push_back(EGL_NONE);
  return eglCreateContext(dpy, haveCfg ? cfg : EGLConfig(nullptr), EGL_NO_CONTEXT, attribs.data());
}
// What the display offers when no tier's context can be made: the versions of its default desktop and ES
// contexts, as their GL_VERSION strings say.
std::string offered(EGLDisplay dpy) {
  using GetString = const unsigned char* (*)(unsigned);
  const auto getString = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
  std::string what;
  for (const EGLenum api : {EGLenum(EGL_OPENGL_API), EGLenum(EGL_OPENGL_ES_API)}) {
    if (!eglBindAPI(api)) continue;
    const EGLint esAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_NONE};  // else ES 1.x, which says nothing
    EGLContext ctx = eglCreateContext(dpy, EGLConfig(nullptr), EGL_NO_CONTEXT, api == EGL_OPENGL_ES_API ? esAttribs : nullptr);
    if (ctx == EGL_NO_CONTEXT) continue;
    if (eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) && getString)
      if (const unsigned char* v = getString(GL_VERSION)) what += (what.empty() ? "" : ", ") + std::string(reinterpret_cast<const char*>(v));
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
  }
  return what.empty() ? tr("it makes no OpenGL context at all") : trf("it offers %s", what.c_str());
}
}  // namespace

namespace {

class EglContext final : public HeadlessContext::Backend {
 public:
  explicit EglContext(bool debug);
  ~EglContext() override;
  void makeCurrent() override;
  const char* name() const override { return "EGL"; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

EglContext::EglContext(bool debug) {
  if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) fail(tr("libEGL could not be loaded"));
  EGLDisplay dpy = EGL_NO_DISPLAY;
  if (GLAD_EGL_MESA_platform_surfaceless && GLAD_EGL_EXT_platform_base)  // client extensions, before any display
    dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY) fail(tr("EGL_MESA_platform_surfaceless is not available"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) fail(tr("eglInitialize failed"));
  gladLoaderLoadEGL(dpy);  // now the display's extensions are known
  if (!GLAD_EGL_KHR_surfaceless_context) fail(tr("EGL_KHR_surfaceless_context is missing"));
  std::string tried;
  for (Tier tier : tiersToTry()) {  // the best first
    EGLContext ctx = createContext(dpy, tier, debug);
    if (ctx == EGL_NO_CONTEXT) {
      tried += (tried.empty() ? "" : ", ") + std::string(tierName(tier));
      continue;
    }
    display_ = dpy, context_ = ctx;
    makeCurrent();
    if (!loadContext(tier, reinterpret_cast<GetProc>(eglGetProcAddress)))
      fail(trf("%s entry points did not load", tierName(tier)));
    if (debug) installDebugOutput();
    return;
  }
  const std::string has = offered(dpy);
  eglTerminate(dpy);
  throw std::runtime_error(trf("headless OpenGL: no %s context here (%s); CG Lab needs GL 4.5 core, GL 4.1 core or OpenGL ES "
                               "3.0 (--gl auto takes the best there is)",
                               tried.c_str(), has.c_str()));
}

EglContext::~EglContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

void EglContext::makeCurrent() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail(tr("eglMakeCurrent failed"));
}

}  // namespace

std::unique_ptr<HeadlessContext::Backend> eglContext(bool debug) { return std::make_unique<EglContext>(debug); }

}  // namespace cglab::gl
