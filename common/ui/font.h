// The panel's font: the CJK UI font (asset cjk_font) with the glyphs of every text the program may show,
// so the atlas stays small (all of CJK would be some 20000 glyphs) and no character shows as '?'. What the
// catalogues cannot know (a typed path, a pasted value) the panel reports and the atlas takes on at once.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <imgui.h>

namespace cglab {

// The code points of UTF-8 text that ImGui can draw (ImWchar: the basic multilingual plane).
std::set<ImWchar> codepoints(const std::string& utf8);

class UiFont {
 public:
  // Loads the font into ImGui's current atlas with ImGui's default (Latin) glyphs and those of `texts`.
  // Without the asset it keeps ImGui's own font and returns the reason (else "").
  std::string load(const std::vector<std::string>& texts);
  // Adds glyphs the atlas lacks; true when it was rebuilt (the renderer backend must upload it again).
  bool add(const std::set<ImWchar>& glyphs);
  // Text `scale` times its size at 96 dpi (glfw_context.h, contentScale): the atlas rasterized again at that
  // size, so that the glyphs stay sharp (ImGui's own font, without the asset, is magnified instead). True when
  // the atlas was rebuilt.
  bool setScale(float scale);
  bool loaded() const { return !file_.empty(); }
  static constexpr float kPixels = 16;  // the text's height at scale 1

 private:
  void build();
  float scale_ = 1;
  std::string file_;
  std::set<ImWchar> glyphs_;
  ImVector<ImWchar> ranges_;  // must outlive the atlas build
};

// Every text the panel may show from the catalogues and the steps (titles, docs, choices): its atlas.
std::vector<std::string> panelTexts();

}  // namespace cglab
