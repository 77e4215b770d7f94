#include "common/ui/panel_image.h"

#include <cstring>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace cglab {

namespace {

template <class T>
void append(std::vector<char>& out, const T* data, size_t n) {
  const char* bytes = reinterpret_cast<const char*>(data);
  out.insert(out.end(), bytes, bytes + n * sizeof(T));
}

// Everything ImGui's OpenGL backend reads from the lists: two frames with equal bytes draw equal pixels.
void drawListBytes(const ImDrawData* d, std::vector<char>& out) {
  out.clear();
  append(out, &d->DisplayPos, 1), append(out, &d->DisplaySize, 1), append(out, &d->FramebufferScale, 1);
  for (int k = 0; k < d->CmdListsCount; ++k) {
    const ImDrawList* list = d->CmdLists[k];
    for (const ImDrawCmd& c : list->CmdBuffer) {
      append(out, &c.ClipRect, 1), append(out, &c.TextureId, 1);
      append(out, &c.VtxOffset, 1), append(out, &c.IdxOffset, 1), append(out, &c.ElemCount, 1);
      append(out, &c.UserCallback, 1);
    }
    append(out, list->IdxBuffer.Data, size_t(list->IdxBuffer.Size));
    append(out, list->VtxBuffer.Data, size_t(list->VtxBuffer.Size));
  }
}

// Whether ImGui draws nothing left of x (display units): no vertex lies there. (Clip rectangles do not
// say: a window's frame is drawn under the whole display's. The panel's own border has its outer,
// transparent edge about one unit left of the panel: the caller allows that.)
bool rightOf(const ImDrawData* d, float x) {
  for (int k = 0; k < d->CmdListsCount; ++k)
    for (const ImDrawVert& v : d->CmdLists[k]->VtxBuffer)
      if (v.pos.x < x) return false;
  return true;
}

}  // namespace

PanelImage::~PanelImage() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &colour_);
}

void PanelImage::resize(int width, int height) {
  if (width == w_ && height == h_) return;
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &colour_);
  w_ = width, h_ = height;
  glGenTextures(1, &colour_);
  glBindTexture(GL_TEXTURE_2D, colour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w_, h_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // one level: complete without mips
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
  drawn_.clear();
}

bool PanelImage::draw(ImDrawData* d, GLuint target, int left, int width, int height, bool onScreen) {
  const float black[] = {0, 0, 0, 1};
  const float leftUnits = float(left) / d->FramebufferScale.x;
  if (!rightOf(d, leftUnits - 1.5f)) {  // over the picture too: straight into the window, the panel's columns cleared
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glEnable(GL_SCISSOR_TEST);
    glScissor(left, 0, width, height);
    glClearBufferfv(GL_COLOR, 0, black);
    glDisable(GL_SCISSOR_TEST);
    ImGui_ImplOpenGL3_RenderDrawData(d);
    drawn_.clear();
    return true;
  }
  resize(width, height);
  drawListBytes(d, next_);
  const bool redraw = next_ != drawn_;
  if (redraw) {  // the lists in the texture's coordinates: the display shifted to the panel's left edge
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glClearBufferfv(GL_COLOR, 0, black);
    const ImVec2 pos = d->DisplayPos, size = d->DisplaySize;
    d->DisplayPos.x += leftUnits;
    d->DisplaySize.x = float(width) / d->FramebufferScale.x;
    ImGui_ImplOpenGL3_RenderDrawData(d);
    d->DisplayPos = pos, d->DisplaySize = size;
    std::swap(drawn_, next_);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  if (!redraw && onScreen) return false;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, width, height, left, 0, left + width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
  return redraw;
}

}  // namespace cglab
