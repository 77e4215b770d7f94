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

class PanelImage {
 public:
  PanelImage() = default;
  ~PanelImage();
  PanelImage(const PanelImage&) = delete;
  PanelImage& operator=(const PanelImage&) = delete;

  // Draws `d` (ImGui::GetDrawData()) into framebuffer `target` (0: the window's back buffer), `height`
  // framebuffer pixels high: the columns from `left` to `left + width` from the kept texture when that holds
  // these lists, all of it directly when anything lies left of `left`. Returns whether the lists were drawn
  // (not copied) this frame. With `onScreen` (the screen shows the kept texture: Presenter::panelOnScreen)
  // unchanged lists leave `target` alone, and the frame presents the scene alone. Leaves `target` bound.
  bool draw(ImDrawData* d, GLuint target, int left, int width, int height, bool onScreen = false);
  // The font atlas changed: the same lists now show other glyphs.
  void forget() { drawn_.clear(); }

 private:
  void resize(int width, int height);
  std::vector<char> drawn_, next_;  // the draw lists the texture holds, and this frame's, as bytes
  GLuint fbo_ = 0, colour_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace cglab
