#include "common/ui/panel_image.h"

#include <cstring>
#include <stdexcept>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "common/gl/tier.h"
#include "common/i18n/text.h"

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

// PanelCopy::Triangle: one triangle over the viewport (the panel's columns), each pixel fetching its texel.
const char* kCopyVertex = R"(
void main() {  // the corners (-1,-1), (3,-1), (-1,3): a triangle whose inside covers the viewport
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
})";
const char* kCopyFragment = R"(
uniform sampler2D panel;
uniform int left;  // the viewport's first column: the texture's column 0
out vec4 colour;
void main() { colour = texelFetch(panel, ivec2(gl_FragCoord.xy) - ivec2(left, 0), 0); })";

// GLSL ES 3.00 and GLSL 4.10 to 4.50 compile it; a GL that does not is refused in these words
const char* kCopyRefused = "this GL does not build the panel's copy shader; update the browser or the GPU driver, or try another browser";

GLuint compiled(GLenum stage, const char* body) {
  const std::string header = gl::shaderHeader();  // the tier's #version and precisions, as every shader's
  const char* parts[] = {header.c_str(), body};
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 2, parts, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    glDeleteShader(shader);
    throw std::runtime_error(tr(kCopyRefused));
  }
  return shader;
}

}  // namespace

PanelImage::~PanelImage() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &colour_);
  glDeleteProgram(program_);
  glDeleteVertexArrays(1, &vao_);
}

void PanelImage::copyInto(GLuint target, int left, int width, int height) {
  if (copy_ == PanelCopy::Blit) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBlitFramebuffer(0, 0, width, height, left, 0, left + width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
    return;
  }
  if (!program_) {
    program_ = glCreateProgram();
    const GLuint vertex = compiled(GL_VERTEX_SHADER, kCopyVertex), fragment = compiled(GL_FRAGMENT_SHADER, kCopyFragment);
    glAttachShader(program_, vertex), glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex), glDeleteShader(fragment);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error(tr(kCopyRefused));
    leftLocation_ = glGetUniformLocation(program_, "left");
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "panel"), 0);
    glGenVertexArrays(1, &vao_);  // no attributes: core profiles draw only with one bound
  }
  glViewport(left, 0, width, height);
  glDisable(GL_DEPTH_TEST), glDisable(GL_BLEND), glDisable(GL_CULL_FACE), glDisable(GL_SCISSOR_TEST);
  glUseProgram(program_);
  glUniform1i(leftLocation_, left);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, colour_);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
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
  copyInto(target, left, width, height);
  return redraw;
}

}  // namespace cglab
