#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/gl/context.h"
#include "common/gl/gl.h"
#include "common/gl/tier.h"
#include "common/i18n/text.h"

namespace cglab::gl {

namespace {
int g_errors = 0;
std::string g_last;

void GLAPIENTRY onMessage(GLenum source, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* msg,
                          const void*) {
  if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;  // Program reports those, with file names
  if (type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH) return;
  ++g_errors;
  g_last = msg;
  std::fprintf(stderr, "%s\n", trf("GL error: %s", msg).c_str());
}
}  // namespace

void installDebugOutput() {
  if (!capabilities().debugOutput) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the error is reported inside the call that made it
  if (capabilities().es) glDebugMessageCallbackKHR(onMessage, nullptr);  // OpenGL ES names KHR_debug's calls so
  else glDebugMessageCallback(onMessage, nullptr);
}

bool debugRequested() {
  const char* v = std::getenv("CGLAB_GL_DEBUG");
  return v && *v && std::string(v) != "0";
}

int debugErrorCount() { return g_errors; }
std::string lastDebugError() { return g_last; }

std::string rendererString() {
  auto s = [](GLenum e) { auto p = glGetString(e); return p ? std::string(reinterpret_cast<const char*>(p)) : "?"; };
  const std::string version = s(GL_VERSION);  // ES's begins "OpenGL ES"
  return s(GL_RENDERER) + " (" + (version.rfind("OpenGL", 0) == 0 ? "" : "OpenGL ") + version + ")";
}

}  // namespace cglab::gl
