#include "common/gl/framebuffer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/gl/tier.h"
#include "common/i18n/text.h"

namespace cglab::gl {

Framebuffer::Framebuffer(int width, int height, ColorFormat color) : w_(width), h_(height), format_(color) {
  create();
}
Framebuffer::Framebuffer(WindowColumns, int width, int height)
    : w_(width), h_(height), format_(ColorFormat::Rgba8), window_(true) {}
Framebuffer::~Framebuffer() { destroy(); }

void Framebuffer::create() {
  if (window_) return;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (w_ < 1 || h_ < 1 || w_ > maxSize || h_ > maxSize)
    throw std::invalid_argument(trf("framebuffer size %dx%d outside 1..%d", w_, h_, int(maxSize)));
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  color_ = attach(GL_COLOR_ATTACHMENT0, format_ == ColorFormat::Float ? GL_RGBA32F : GL_RGBA8);
  depth_ = attach(GL_DEPTH_ATTACHMENT, GL_DEPTH_COMPONENT24);
  bind(false);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(tr("framebuffer incomplete"));
}

GLuint Framebuffer::attach(GLenum attachment, GLenum format) const {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, format, w_, h_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
  return rb;
}

void Framebuffer::destroy() {
  if (window_) return;
  glDeleteFramebuffers(1, &fbo_);
  GLuint rbs[] = {color_, aov_, depth_};
  glDeleteRenderbuffers(3, rbs);  // 0 (no AOV attachment yet) is ignored
  aov_ = 0;
}

void Framebuffer::resize(int width, int height) {
  if (width == w_ && height == h_) return;
  destroy();
  w_ = width, h_ = height;
  create();
}

void Framebuffer::bind(bool aov) const {
  if (window_) {
    if (aov) throw std::logic_error("an AOV pass into the window's back buffer");
    const GLenum back = GL_BACK;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDrawBuffers(1, &back);
    glViewport(0, 0, w_, h_);
    return;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  if (aov && !aov_) aov_ = attach(GL_COLOR_ATTACHMENT1, GL_RGBA32F);
  const GLenum bufs[] = {GL_COLOR_ATTACHMENT0, aov ? GLenum(GL_COLOR_ATTACHMENT1) : GLenum(GL_NONE)};
  glDrawBuffers(2, bufs);
  aovBound_ = aov;
  glViewport(0, 0, w_, h_);
}

void Framebuffer::clear() const {
  const float black[] = {0, 0, 0, 1}, none[] = {0, 0, 0, 0};
  const float far = 1;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);  // the draw buffers bind() chose are the framebuffer's own
  if (window_) glEnable(GL_SCISSOR_TEST), glScissor(0, 0, w_, h_);  // the scene's columns, not the panel's
  glClearBufferfv(GL_COLOR, 0, black);
  if (aovBound_) glClearBufferfv(GL_COLOR, 1, none);
  glClearBufferfv(GL_DEPTH, 0, &far);
  if (window_) glDisable(GL_SCISSOR_TEST);
}

namespace {
template <class T>
std::vector<T> readFlipped(GLuint fbo, GLenum attachment, int w, int h, int channels, GLenum format, GLenum type) {
  std::vector<T> raw(size_t(w) * h * channels), out(raw.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glReadBuffer(attachment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, type, raw.data());
  const size_t row = size_t(w) * channels;
  for (int y = 0; y < h; ++y)  // GL's row 0 is the bottom; images start at the top
    std::memcpy(&out[size_t(h - 1 - y) * row], &raw[size_t(y) * row], row * sizeof(T));
  return out;
}
}  // namespace

std::vector<float> Framebuffer::readColorFloat() const {
  return readFlipped<float>(fbo_, window_ ? GL_BACK : GL_COLOR_ATTACHMENT0, w_, h_, 4, GL_RGBA, GL_FLOAT);
}

std::vector<unsigned char> Framebuffer::readColor() const {
  if (format_ == ColorFormat::Float) return quantizeRgb8(readColorFloat());
  return rgbOf(readFlipped<unsigned char>(fbo_, window_ ? GL_BACK : GL_COLOR_ATTACHMENT0, w_, h_, 4, GL_RGBA, GL_UNSIGNED_BYTE));
}

std::vector<unsigned char> rgbOf(const std::vector<unsigned char>& rgba) {
  std::vector<unsigned char> rgb(rgba.size() / 4 * 3);
  for (size_t i = 0, n = rgba.size() / 4; i < n; ++i) std::memcpy(&rgb[3 * i], &rgba[4 * i], 3);
  return rgb;
}

std::vector<unsigned char> quantizeRgb8(const std::vector<float>& f) {
  std::vector<unsigned char> rgb(f.size() / 4 * 3);
  for (size_t i = 0, n = f.size() / 4; i < n; ++i)
    for (size_t c = 0; c < 3; ++c) {
      const float v = f[4 * i + c];
      rgb[3 * i + c] = v > 0 ? (unsigned char)(std::lround(std::min(v, 1.0f) * 255.0f)) : 0;  // NaN fails v > 0
    }
  return rgb;
}

std::vector<float> Framebuffer::readAov() const {
  return readFlipped<float>(fbo_, GL_COLOR_ATTACHMENT1, w_, h_, 4, GL_RGBA, GL_FLOAT);
}

namespace {
double nowMs() { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

GpuTimer::GpuTimer() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  // OpenGL ES 3.0 has no timer query at all (EXT_disjoint_timer_query is not loaded): the clock there too
  wallClock_ = (renderer && std::strstr(renderer, "llvmpipe")) || capabilities().es;
  if (!wallClock_) glGenQueries(1, &query_);
}
GpuTimer::~GpuTimer() { glDeleteQueries(1, &query_); }  // 0 (llvmpipe) is ignored

void GpuTimer::begin() {
  if (!wallClock_) return glBeginQuery(GL_TIME_ELAPSED, query_);
  glFinish();  // what came before is not this frame's
  beganMs_ = nowMs();
}

void GpuTimer::end() {
  if (!wallClock_) return glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  wallMs_ = nowMs() - beganMs_;
}

double GpuTimer::ms() {
  if (wallClock_) return wallMs_;
  GLuint64 ns = 0;
  glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
  return double(ns) * 1e-6;
}

}  // namespace cglab::gl
