#include "common/gl/errors.h"

#include <stdexcept>

#include "common/gl/gl.h"
#include "common/i18n/text.h"

namespace cglab::gl {

namespace {

const char* errorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    default: return "an unknown GL error";
  }
}

// glGetError returns one flag a call; a lost context keeps returning one, so the loop is bounded.
constexpr int kMaxFlags = 8;

}  // namespace

void throwOnGlError(const std::string& what) {
  std::string names;
  bool oom = false;
  for (int k = 0; k < kMaxFlags; ++k) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    oom = oom || e == GL_OUT_OF_MEMORY;
    names += (names.empty() ? "" : ", ") + std::string(errorName(e));
  }
  if (names.empty()) return;
  throw std::runtime_error(trf("%s in %s; nothing was written%s", names.c_str(), what.c_str(),
                               oom ? tr(" (the GL ran out of memory: render smaller)").c_str() : ""));
}

void clearGlErrors() {
  for (int k = 0; k < kMaxFlags && glGetError() != GL_NO_ERROR; ++k) {}
}

}  // namespace cglab::gl
