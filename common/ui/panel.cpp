#include "common/ui/panel.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/assets/assets.h"
#include "common/gl/tier.h"
#include "common/i18n/text.h"
#include "common/ui/font.h"

namespace cglab {

namespace {
void section(const std::string& label) {  // ImGui 1.86 has no SeparatorText
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextDisabled("%s", label.c_str());
}

const ImVec4 kErrorColour(1, 0.35f, 0.35f, 1), kWarningColour(1.0f, 0.6f, 0.2f, 1);
}  // namespace

const char* Panel::seen(const std::string& text) {
  // every atlas holds printable ASCII (UiFont::build adds ImGui's default ranges, and so does ImGui's own
  // font): most texts need no decoding
  if (std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c < 0x7f; })) return text.c_str();
  const ImFont* font = ImGui::GetFont();
  for (ImWchar c : codepoints(text))
    if (!font->FindGlyphNoFallback(c)) missing_.insert(c);
  return text.c_str();
}

void Panel::wrapped(const std::string& text, const ImVec4* colour) {
  if (colour) ImGui::PushStyleColor(ImGuiCol_Text, *colour);
  ImGui::TextWrapped("%s", seen(text));
  if (colour) ImGui::PopStyleColor();
}

// A parameter's row: its display name in the current language with the lecture's name beside it, then its
// widget; the tooltip gives the meaning, unit and range (and a choice's meaning).
bool Panel::widget(const std::string& step, const ParamDecl& d, ParamSet& p) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  const std::string label = shownLabel(step, d);
  const ImVec2 start = ImGui::GetCursorScreenPos();
  const float columnEnd = start.x + ImGui::GetContentRegionAvail().x;
  ImGui::TextUnformatted(seen(label));
  float right = ImGui::GetItemRectMax().x;
  if (label != d.name) {  // the lecture's name beside the label where the column holds both, else under it: never cut
    const float beside = ImGui::GetStyle().ItemSpacing.x + ImGui::CalcTextSize(d.name.c_str()).x;
    if (right + beside <= columnEnd) ImGui::SameLine();
    ImGui::TextDisabled("%s", d.name.c_str());
    right = std::max(right, ImGui::GetItemRectMax().x);
  }
  labelRects_[d.name] = {start, ImVec2(right, ImGui::GetItemRectMax().y)};
  auto tip = [&] {  // built only for the row under the mouse, not for every row every frame
    return tr(d.doc) + (d.unit.empty() ? "" : "\n" + tr("unit: ") + d.unit) + "\n" + d.rangeText() + "\n" +
           tr("Ctrl+click a slider to type a value");
  };
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", seen(tip()));
  ImGui::TableNextColumn();
  ImGui::SetNextItemWidth(-FLT_MIN);
  const std::string id = "##" + d.name;
  bool changed = false;
  std::array<double, 3> v = p.value(d.name);
  const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (d.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  switch (d.type) {
    case ParamType::Image: case ParamType::Mesh: {  // an asset name or a file path, taken when Enter is pressed
      char buf[1024];
      std::snprintf(buf, sizeof buf, "%s", p.str(d.name).c_str());
      const bool entered = ImGui::InputText(id.c_str(), buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue);
      seen(buf);  // typed or pasted characters join the font atlas
      rects_[d.name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", seen(tip()));
      if (!entered) return false;
      // empty is "none" where the parameter allows it (ParamSet::set refuses it elsewhere); a name that is
      // neither an asset nor an existing file is refused here, so the last good value keeps rendering
      const std::string text = buf;
      try {
        if (!text.empty() && !findAsset(text) && !findGeneratedAsset(text) && !std::filesystem::exists(text))
          throw InputError(trf("parameter '%s': no asset or file '%s'; give %s", d.name.c_str(), text.c_str(),
                               d.rangeText().c_str()));
        p.set(d.name, text);
        entryError_.clear();
        return true;
      } catch (const InputError& e) {
        entryError_ = e.what();
        return false;
      }
    }
    case ParamType::Float:
      changed = ImGui::SliderScalar(id.c_str(), ImGuiDataType_Double, &v[0], &d.min, &d.max, "%.4g", flags);
      break;
    case ParamType::Int: {
      int x = int(v[0]), lo = int(d.min), hi = int(d.max);
      changed = ImGui::SliderInt(id.c_str(), &x, lo, hi, "%d", flags);
      v[0] = x;
      break;
    }
    case ParamType::Bool: {
      bool x = v[0] != 0;
      changed = ImGui::Checkbox(id.c_str(), &x);
      v[0] = x;
      break;
    }
    case ParamType::Enum: {
      const size_t now = size_t(v[0]);
      if (ImGui::BeginCombo(id.c_str(), seen(shownChoice(step, d, now)))) {
        for (size_t k = 0; k < d.choices.size(); ++k) {
          const std::string why = unavailableChoice(d, k);  // the GL tier cannot draw it: shown, not chosen
          if (!why.empty()) ImGui::BeginDisabled();
          if (ImGui::Selectable(seen(shownChoice(step, d, k)), k == now)) v[0] = double(k), changed = k != now;
          if (!why.empty()) ImGui::EndDisabled();
          if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("%s", seen(why.empty() ? shownChoiceMeaning(step, d, k) : why));
        }
        ImGui::EndCombo();
      }
      break;
    }
    case ParamType::Vec3:
      changed = ImGui::SliderScalarN(id.c_str(), ImGuiDataType_Double, v.data(), 3, &d.min, &d.max, "%.3g", flags);
      break;
  }
  rects_[d.name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (ImGui::IsItemHovered()) {
    const std::string meaning = d.type == ParamType::Enum ? shownChoiceMeaning(step, d, size_t(v[0])) : "";
    ImGui::SetTooltip("%s", seen(meaning.empty() ? tip() : meaning + "\n\n" + tip()));
  }
  if (changed) p.setValue(d.name, v);
  return changed;
}

// The parameters of one group in a two-column table: names left, widgets right.
bool Panel::table(const std::string& step, const std::string& group, ParamSet& p) {
  bool changed = false;
  if (!ImGui::BeginTable(("##params " + group).c_str(), 2, ImGuiTableFlags_SizingStretchProp)) return false;
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, 185);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
  for (const auto& d : p.decls())
    if (d.group == group) changed |= widget(step, d, p);
  ImGui::EndTable();
  return changed;
}

bool Panel::draw(const std::vector<StepInfo>& stepList, int& current, ParamSet& p, const FrameStats& s,
                 const PanelStatus& status, const std::vector<Note>& notes, const std::string& inputError) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - kWidth, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kWidth, display.y), ImGuiCond_Always);
  ImGui::Begin("CG Lab", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const StepInfo& info = stepList[size_t(current)];

  // the step, the language, the help line
  ImGui::SetNextItemWidth(kWidth - 150);
  const bool switching = ImGui::BeginCombo("##step", (info.id + "  " + info.slug).c_str());
  rects_["(step)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (switching) {
    for (size_t k = 0; k < stepList.size(); ++k) {
      if (ImGui::Selectable((stepList[k].id + "  " + stepList[k].slug).c_str(), int(k) == current)) current = int(k);
      rects_["(step) " + stepList[k].id] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  const char* languages[] = {"English", "中文"};
  int lang = language() == Lang::Zh ? 1 : 0;
  const bool relabelled = ImGui::Combo("##language", &lang, languages, 2);
  if (relabelled) setLanguage(lang ? Lang::Zh : Lang::En);
  rects_["(language)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  wrapped(shownTitle(info.title));
  if (helpShown_)
    wrapped(tr("drag: orbit the camera · wheel: zoom · Ctrl+click a slider: type a value · Esc: close this, then quit · Ctrl+Q: quit · "
               "? or F1: this help"));
  else
    ImGui::TextDisabled("%s", seen(tr("? or F1: help")));
  ImGui::TextDisabled("%s", gl::tierName(gl::capabilities().tier));  // the GL tier drawing the picture

  // what is wrong, and the frame rate, before the parameters: seen without scrolling
  const ImVec2 errorsTop = ImGui::GetCursorScreenPos();
  if (!inputError.empty() || !entryError_.empty()) {
    section(tr("input error"));
    if (!entryError_.empty()) wrapped(entryError_, &kErrorColour);
    if (!inputError.empty()) wrapped(inputError, &kErrorColour);
  }
  for (const auto& e : s.errors) {
    section(tr("shader error (last good program still running)"));
    wrapped(e, &kErrorColour);
  }
  rects_["(errors)"] = {errorsTop, ImVec2(errorsTop.x + kWidth, ImGui::GetCursorScreenPos().y)};
  ImGui::Separator();
  if (status.fps > 0)
    ImGui::TextUnformatted(seen(trf("%.1f fps   %.2f ms a frame   CPU %.2f ms", status.fps, status.frameMs, status.cpuMs)));
  else
    ImGui::TextDisabled("%s", seen(tr("idle: redrawn only when something changes")));
  rects_["(cost)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};

  bool changed = relabelled;  // the notes are written again, in the new language
  section(tr("parameters"));
  changed |= table(info.id, "", p);
  if (ImGui::Button(seen(tr("reset to defaults")))) p.reset(), changed = true;
  rects_["(reset)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (p.has("time")) {
    ImGui::SameLine();
    ImGui::Checkbox(seen(tr("play (advance time)")), &playing_);
  }
  for (const auto& [group, heading] : {std::pair<std::string, std::string>{"light", "light and material"},
                                       {"camera", "camera (drag and wheel in the picture)"}}) {
    bool any = false;
    for (const auto& d : p.decls()) any |= d.group == group;
    if (any && ImGui::CollapsingHeader(seen(tr(heading)))) changed |= table(info.id, group, p);
  }

  measuredOpen_ = ImGui::CollapsingHeader(seen(tr("measured")), ImGuiTreeNodeFlags_DefaultOpen);
  if (measuredOpen_) {
    const char* tier = gl::tierName(gl::capabilities().tier);
    if (!measuringPossible()) {  // shaders/common/counters.glsl
      wrapped(trf("not measured on %s: counting needs GL 4.3's storage buffers or float colour targets "
                  "(EXT_color_buffer_float)", tier), &kWarningColour);
    } else {
      if (countingOfThisGl() == Counting::PerPixel)
        wrapped(trf("counted per visible pixel (%s has no storage buffers): a fragment hidden behind another is "
                    "not counted", tier), &ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
      if (status.measuredAgoS < 0)
        ImGui::TextDisabled("%s", seen(tr("measuring...")));
      else
        ImGui::TextDisabled("%s", seen(trf("one frame in %.1f s is measured (%.1f s ago), GPU %.2f ms", kSampleS,
                                           status.measuredAgoS, status.gpuMs)));
    }
    ImGui::TextUnformatted(seen(trf("vertices %zu   triangles %zu", s.vertices, s.triangles)));
    ImGui::TextUnformatted(seen(trf("buffers %.1f KiB   textures %.1f KiB", s.bufferBytes / 1024.0, s.textureBytes / 1024.0)));
    for (const auto& n : notes) wrapped(tr(n.label) + ": " + n.text, n.warning ? &kWarningColour : nullptr);
  }
  ImGui::End();
  return changed;
}

}  // namespace cglab
