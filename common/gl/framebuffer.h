// The framework-owned framebuffer every step draws into, in a window and headless alike:
// attachment 0 = the shaded colour, RGBA8 (what a PNG and the screen hold: GL rounds clamp(c, 0, 1)·255 as
// quantizeRgb8 does) or RGBA32F where the floats are kept (a test that must see a NaN or a value above 1, a
// supersampled figure, a flicker measurement: measured, RGBA32F costs 10.1's frame +2-3 ms on llvmpipe);
// attachment 1 = the AOV being captured (RGBA32F: xyz value, w = coverage), made on the first AOV pass;
// depth 24.
#pragma once

#include <vector>

#include "common/gl/gl.h"

namespace cglab::gl {

enum class ColorFormat { Rgba8, Float };

class Framebuffer {
 public:
  Framebuffer(int width, int height, ColorFormat color = ColorFormat::Rgba8);
  // The window's back buffer (framebuffer 0), its left `width` columns: the window's scene is drawn there
  // directly, not into an FBO blitted over (the blit cost 10.1's window frame 1.6 of 10.9 ms on llvmpipe).
  // Clears stay within those columns; no AOV attachment.
  struct WindowColumns {};
  Framebuffer(WindowColumns, int width, int height);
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
  std::vector<float> readColorFloat() const;     // RGBA as floats: as written with ColorFormat::Float
  std::vector<float> readAov() const;            // RGBA32F

 private:
  void create();
  void destroy();
  GLuint attach(GLenum attachment, GLenum format) const;  // a renderbuffer of this size, attached to the bound FBO
  int w_, h_;
  ColorFormat format_;
  bool window_ = false;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  mutable GLuint aov_ = 0;  // made on the first bind(true)
  mutable bool aovBound_ = false;
};

// RGBA floats to RGB8 as the PNGs hold them: round(clamp(c, 0, 1) · 255), NaN as 0.
std::vector<unsigned char> quantizeRgb8(const std::vector<float>& rgba);
// RGBA8 to RGB8. GL_RGBA with GL_UNSIGNED_BYTE is the one read-back of an 8-bit colour buffer every GL has
// (OpenGL ES reads no GL_RGB).
std::vector<unsigned char> rgbOf(const std::vector<unsigned char>& rgba);

// GPU time of the commands between begin() and end(): a GL_TIME_ELAPSED query, or on llvmpipe the wall clock
// from a glFinish at begin() to one at end(). llvmpipe's query restarts in every tile a rasterizer thread
// draws (Mesa 22.3 lp_rast.c) and so spans one tile: 0.01 ms for a 10 ms frame of 10.1 at 1280x720.
// Waiting there costs the window nothing it would not pay anyway: its present waits for the frame too.
class GpuTimer {
 public:
  GpuTimer();
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;
  void begin();
  void end();
  double ms();  // the time of the last begin() .. end(), waiting for it if the GPU is not done

 private:
  GLuint query_ = 0;
  bool wallClock_ = false;  // llvmpipe
  double beganMs_ = 0, wallMs_ = 0;
};

}  // namespace cglab::gl
