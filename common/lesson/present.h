// Putting a window's frame on the screen. A frame whose panel is the one the screen already shows need not
// copy the kept panel into the back buffer (PanelImage: about 1 ms of 10.1's 7.4 ms window frame on
// llvmpipe, docs/architecture.md "Speed") if only the scene's columns are presented. GLX_MESA_copy_sub_buffer
// (Mesa's GLX: llvmpipe and the DRI drivers under X) copies a rectangle of the back buffer to the front and
// leaves the rest of the front as it was. Without it (another GLX, Wayland, EGL) every frame is swapped whole.
#pragma once

struct GLFWwindow;

namespace cglab {

class Presenter {
 public:
  // `window`'s context must be current. `vsync`: its swap interval is 1, so a partial present waits for the
  // monitor's refresh as a swap would (a drag must not redraw the scene hundreds of times a second).
  Presenter(GLFWwindow* window, bool vsync);
  // Whether the front buffer shows the kept panel, so that this frame may present the scene alone: the
  // extension is there, a whole frame was presented since the window was last exposed, and no other picture
  // (a "too small" message) was presented since.
  bool panelOnScreen() const { return copySubBuffer_ && panelShown_; }
  void presentScene(int width, int height);  // the columns [0, width) of the back buffer; the panel stays
  void presentWhole(bool panel = true);      // swapped whole; `panel`: with the kept panel in its columns
  void exposed() { panelShown_ = false; }    // the window system may have lost the front buffer's pixels

 private:
  GLFWwindow* window_;
  void (*copySubBuffer_)() = nullptr;  // glXCopySubBufferMESA, as glXGetProcAddress gives it
  void* display_ = nullptr;
  unsigned long drawable_ = 0;
  bool panelShown_ = false;
  double period_ = 0, lastPresent_ = 0;  // s; period 0: no waiting
};

}  // namespace cglab
