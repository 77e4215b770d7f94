// The panel's pixels, kept from one frame to the next. ImGui's draw lists are drawn into a texture only in
// the frames where they change (a slider moved, the mouse over another row, the rate text every half
// second), and the texture is copied into the window's panel columns in every frame: drawn in every frame,
// the panel cost 10.1's window frame 3.3 ms of 10.9 on llvmpipe (docs/architecture.md, "Speed"). Where
// ImGui draws left of the panel (an open list over the picture, a tooltip), the lists go straight to the
// window in that frame.
#pragma once

#include <vector>

#include "common/gl/gl.h"

struct ImDrawData;

namespace cglab {

// How the kept texture reaches the window: glBlitFramebuffer, or a triangle that fetches each texel. Each is
// the faster where it is the default, measured on 10.1's 380x720 panel: on llvmpipe the blit takes 0.02 ms
// and the triangle 0.5-0.9 ms; in Chromium's WebGL2 (ANGLE on SwiftShader) the blit made 10.1's frame
// 11.1 ms and the triangle 9.25 ms (`cglab bench web`, docs/web.md "Speed").
enum class PanelCopy { Blit, Triangle };
#ifdef __EMSCRIPTEN__
constexpr PanelCopy kPanelCopy = PanelCopy::Triangle;
#else
constexpr PanelCopy kPanelCopy = PanelCopy::Blit;
#endif

class PanelImage {
 public:
  explicit PanelImage(PanelCopy copy = kPanelCopy) : copy_(copy) {}
  ~PanelImage();
  PanelImage(const PanelImage&) = delete;
  PanelImage& operator=(const PanelImage&) = delete;

  // Draws `d` (ImGui::GetDrawData()) into framebuffer `target` (0: the window's back buffer), `height`
  // framebuffer pixels high: the columns from `left` to `left + width` from the kept texture when that holds
  // these lists, all of it directly when anything lies left of `left`. Returns whether the lists were drawn
  // (not copied) this frame. With `onScreen` (the screen shows the kept texture: Presenter::panelOnScreen)
  // unchanged lists leave `target` alone, and the frame presents the scene alone. Leaves `target` bound (and
  // after a PanelCopy::Triangle depth test, blending, culling and the scissor off: the scene pass sets them).
  bool draw(ImDrawData* d, GLuint target, int left, int width, int height, bool onScreen = false);
  // The font atlas changed: the same lists now show other glyphs.
  void forget() { drawn_.clear(); }

 private:
  void resize(int width, int height);
  void copyInto(GLuint target, int left, int width, int height);  // the texture into `target`'s columns from `left`
  PanelCopy copy_;
  std::vector<char> drawn_, next_;  // the draw lists the texture holds, and this frame's, as bytes
  GLuint fbo_ = 0, colour_ = 0;
  GLuint program_ = 0, vao_ = 0;  // PanelCopy::Triangle's program, made on first use, and its empty vertex array
  GLint leftLocation_ = -1;
  int w_ = 0, h_ = 0;
};

}  // namespace cglab
