// The framework-owned framebuffer every step draws into, in a window and headless alike:
// attachment 0 = the shaded colour as the shader computed it (RGBA32F, so a test sees a NaN or a value
// above 1; the PNG gets it rounded to 8 bits), attachment 1 = the AOV being captured (RGBA32F: xyz value,
// w = coverage), depth 24.
#pragma once

#include <vector>

#include "common/gl/gl.h"

namespace cglab::gl {

class Framebuffer {
 public:
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  void resize(int width, int height);
  // Binds for drawing; the AOV attachment takes the shader's second output only when `aov` is set, so a
  // shaded pass neither clears nor writes it (measured: 20-25 % of a 10.1 frame on llvmpipe).
  void bind(bool aov = false) const;
  void clear() const;  // colour black, depth 1, and the AOV (0,0,0,0) when bound for it
  int width() const { return w_; }
  int height() const { return h_; }
  GLuint id() const { return fbo_; }
  // Read back, top row first (image order).
  std::vector<unsigned char> readColor() const;  // RGB8: round(clamp(c, 0, 1) · 255), NaN as 0
  std::vector<float> readColorFloat() const;     // RGBA32F as written
  std::vector<float> readAov() const;            // RGBA32F

 private:
  void create();
  void destroy();
  int w_, h_;
  GLuint fbo_ = 0, color_ = 0, aov_ = 0, depth_ = 0;
  mutable bool aovBound_ = false;
};

// RGBA floats to RGB8 as the PNGs hold them: round(clamp(c, 0, 1) · 255), NaN as 0.
std::vector<unsigned char> quantizeRgb8(const std::vector<float>& rgba);

// GPU time of the commands between begin() and end(), from GL_TIME_ELAPSED queries (two in flight, so
// reading the previous frame's result never stalls the pipeline).
class GpuTimer {
 public:
  GpuTimer();
  ~GpuTimer();
  void begin();
  void end();
  double lastMs() const { return last_; }  // most recent finished measurement
  double waitMs();                          // blocks until the latest measurement is available

 private:
  GLuint q_[2] = {};
  int frame_ = 0;
  double last_ = 0;
};

}  // namespace cglab::gl
