#include "common/ui/font.h"

#include "common/lesson/step.h"
#include "common/assets/assets.h"
#include "common/i18n/text.h"

namespace cglab {

std::set<ImWchar> codepoints(const std::string& s) {
  std::set<ImWchar> out;
  for (size_t k = 0; k < s.size();) {
    const auto c = static_cast<unsigned char>(s[k]);
    const int n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || k + size_t(n) > s.size()) {  // not UTF-8: ImGui draws U+FFFD
      out.insert(0xFFFD), ++k;
      continue;
    }
    unsigned cp = n == 1 ? c : c & (0x7F >> n);
    for (int j = 1; j < n; ++j) cp = (cp << 6) | (static_cast<unsigned char>(s[k + size_t(j)]) & 0x3F);
    if (cp >= 0x20 && cp <= 0xFFFF) out.insert(ImWchar(cp));
    k += size_t(n);
  }
  return out;
}

std::string UiFont::load(const std::vector<std::string>& texts) {
  try {
    file_ = resolveInput("cjk_font", "cjk_font");
  } catch (const InputError& e) {
    return e.what();
  }
  for (const auto& t : texts)
    for (ImWchar c : codepoints(t)) glyphs_.insert(c);
  glyphs_.insert(0xFFFD);
  build();
  return "";
}

bool UiFont::add(const std::set<ImWchar>& glyphs) {
  const size_t before = glyphs_.size();
  glyphs_.insert(glyphs.begin(), glyphs.end());
  if (!loaded() || glyphs_.size() == before) return false;
  build();
  return true;
}

bool UiFont::setScale(float scale) {
  if (scale == scale_) return false;
  scale_ = scale;
  if (!loaded()) {
    ImGui::GetIO().FontGlobalScale = scale;
    return false;
  }
  build();
  return true;
}

void UiFont::build() {
  ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
  atlas.Clear();
  ImFontGlyphRangesBuilder builder;
  builder.AddRanges(atlas.GetGlyphRangesDefault());
  for (ImWchar c : glyphs_) builder.AddChar(c);
  ranges_.clear();
  builder.BuildRanges(&ranges_);
  atlas.AddFontFromFileTTF(file_.c_str(), kPixels * scale_, nullptr, ranges_.Data);
  atlas.Build();
}

std::vector<std::string> panelTexts() {
  std::vector<std::string> v = catalogueTexts();
  for (const auto& make : steps()) {
    const auto step = make();
    v.push_back(step->info().title);
    for (const auto& d : step->params()) v.insert(v.end(), {d.doc, d.unit, d.rangeText()});
  }
  return v;
}

}  // namespace cglab
