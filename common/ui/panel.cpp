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

void Panel::tooltip(const std::string& text) {
  tooltip_ = text;
  ImGui::SetTooltip("%s", seen(text));
}

void Panel::wrapped(const std::string& text, const ImVec4* colour) {
  if (colour) ImGui::PushStyleColor(ImGuiCol_Text, *colour);
  ImGui::TextWrapped("%s", seen(text));
  if (colour) ImGui::PopStyleColor();
}

// A parameter's row: its display name in the current language with the lecture's name beside it, then its
// widget; the tooltip gives the meaning, unit and range (and a choice's meaning). A refused value stays in its
// field (`refused`: drawn from the last good value instead; or an entry refused here), the reason under it.
bool Panel::widget(const std::string& step, const ParamDecl& d, ParamSet& p, const LastGood::Refusal* refused) {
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
  const bool slider = d.type == ParamType::Float || d.type == ParamType::Int || d.type == ParamType::Vec3;
  auto tip = [&] {  // built only for the row under the mouse, not for every row every frame
    return tr(d.doc) + (d.unit.empty() ? "" : "\n" + tr("unit: ") + d.unit) + "\n" + d.rangeText() +
           (slider ? "\n" + tr("Ctrl+click a slider to type a value") : "");
  };
  if (ImGui::IsItemHovered()) tooltip(tip());
  ImGui::TableNextColumn();
  ImGui::SetNextItemWidth(-FLT_MIN);
  const std::string id = "##" + d.name;
  bool changed = false;
  std::array<double, 3> v = p.value(d.name);
  // typed values go through take(), which says what it did with them: the slider's own text input, which
  // clamps and drops text silently, is off
  const ImGuiSliderFlags flags = ImGuiSliderFlags_NoInput | (d.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  const auto entered = refusedEntries_.find(d.name);
  auto reason = [&] {  // under the field
    if (refused) wrapped(trf("not taken: drawn with '%s'", refused->drawn.c_str()), &kErrorColour);
    else if (refusedEntries_.count(d.name)) wrapped(tr("not taken"), &kErrorColour);
  };
  if (editing_ == d.name) {
    changed = typed(d, p);
    rects_[d.name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
    reason();
    return changed;
  }
  switch (d.type) {
    case ParamType::Image: case ParamType::Mesh: {  // an asset name or a file path, taken when Enter is pressed
      char buf[1024];
      const std::string& shown = entered != refusedEntries_.end() ? entered->second.typed : p.str(d.name);
      std::snprintf(buf, sizeof buf, "%s", shown.c_str());
      if (ImGui::InputText(id.c_str(), buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) changed = take(d, buf, p);
      seen(buf);  // typed or pasted characters join the font atlas
      break;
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
            tooltip(why.empty() ? shownChoiceMeaning(step, d, k) : why);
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
  if (slider && editing_.empty() && ImGui::IsItemActivated() && ImGui::GetIO().KeyCtrl) {
    // Ctrl+click: the value is typed instead (the click's own slide is not taken)
    editing_ = d.name, focusEdit_ = true, changed = false;
    editStart_ = d.format(p.value(d.name));
    std::snprintf(editText_, sizeof editText_, "%s", editStart_.c_str());
  }
  if (ImGui::IsItemHovered() && editing_.empty()) {
    const std::string meaning = d.type == ParamType::Enum ? shownChoiceMeaning(step, d, size_t(v[0])) : "";
    tooltip(meaning.empty() ? tip() : meaning + "\n\n" + tip());
  }
  if (changed && !d.isText()) p.setValue(d.name, v);
  reason();
  return changed;
}

// The text field of a number being typed: Enter, or a click elsewhere, takes what it holds; Esc (ImGui puts
// back the text it began with) takes nothing.
bool Panel::typed(const ParamDecl& d, ParamSet& p) {
  if (focusEdit_) ImGui::SetKeyboardFocusHere(), focusEdit_ = false;
  const std::string id = "##typed " + d.name;
  const bool entered = ImGui::InputText(id.c_str(), editText_, sizeof editText_,
                                        ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  if (!entered && !ImGui::IsItemDeactivated()) return false;
  editing_.clear();
  return editText_ != editStart_ && take(d, editText_, p);
}

// A value typed into a field, checked before it replaces the last good one: a number out of range is set to
// the nearest end of it, and the notice says so; text that is no value, or a file that does not exist, is
// refused with the reason and kept in the field. An empty image or mesh is "none" where the parameter allows
// it (ParamSet::set refuses it elsewhere).
bool Panel::take(const ParamDecl& d, const std::string& text, ParamSet& p) {
  notice_.clear();
  try {
    if (d.isText()) {
      requireInput(d, text);
      p.set(d.name, text);
    } else {
      bool clamped = false;
      const std::array<double, 3> v = d.parse(text, true, &clamped);  // throws for text that is no value
      p.setValue(d.name, v);
      if (clamped)
        notice_ = trf("%s: %s → %s (range %s)", d.name.c_str(), text.c_str(), d.format(v).c_str(), d.rangeText().c_str());
    }
    refusedEntries_.erase(d.name);
    entries_.push_back({d.name, text, p.text(d.name), true});
    return true;
  } catch (const InputError& e) {
    refusedEntries_[d.name] = {text, e.what()};
    entries_.push_back({d.name, text, "", false});
    return false;
  }
}

// The parameters of one group in a two-column table: names left, widgets right.
bool Panel::table(const std::string& step, const std::string& group, ParamSet& p,
                  const std::map<std::string, LastGood::Refusal>& refused) {
  bool changed = false;
  if (!ImGui::BeginTable(("##params " + group).c_str(), 2, ImGuiTableFlags_SizingStretchProp)) return false;
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, 185 * scale_);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
  for (const auto& d : p.decls()) {
    if (d.group != group) continue;
    const auto r = refused.find(d.name);
    changed |= widget(step, d, p, r == refused.end() ? nullptr : &r->second);
  }
  ImGui::EndTable();
  return changed;
}

void Panel::setScale(float scale) {
  scale_ = scale;
  ImGuiStyle style;  // ImGui's default, dark, at 96 dpi: scaled from it, never from a style scaled before
  ImGui::StyleColorsDark(&style);
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

std::map<std::string, std::string> Panel::entryErrors() const {
  std::map<std::string, std::string> errors;
  for (const auto& [name, r] : refusedEntries_) errors[name] = r.why;
  return errors;
}

bool Panel::draw(const std::vector<StepInfo>& stepList, int& current, ParamSet& p, const FrameStats& s,
                 const PanelStatus& status, const std::vector<Note>& notes, const std::string& inputError,
                 const std::map<std::string, LastGood::Refusal>& refused) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - width(), 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width(), display.y), ImGuiCond_Always);
  ImGui::Begin("CG Lab", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  tooltip_.clear();
  // a slider's handle see-through, so that the value drawn over it stays readable
  for (ImGuiCol c : {ImGuiCol_SliderGrab, ImGuiCol_SliderGrabActive}) {
    ImVec4 colour = ImGui::GetStyleColorVec4(c);
    colour.w = 0.45f;
    ImGui::PushStyleColor(c, colour);
  }
  const StepInfo& info = stepList[size_t(current)];

  // the step, the language, the help line
  ImGui::SetNextItemWidth((kWidth - 150) * scale_);
  const bool switching = ImGui::BeginCombo("##step", (info.id + "  " + info.slug).c_str());
  rects_["(step)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (switching) {
    for (size_t k = 0; k < stepList.size(); ++k) {
      if (ImGui::Selectable((stepList[k].id + "  " + stepList[k].slug).c_str(), int(k) == current) && int(k) != current)
        current = int(k), forget();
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
               "?\u00a0or\u00a0F1: this help"));  // no-break spaces: the key's name is not cut at a line's end
  else
    ImGui::TextDisabled("%s", seen(tr("? or F1: help")));
  ImGui::TextDisabled("%s", gl::tierName(gl::capabilities().tier));  // the GL tier drawing the picture

  // what is wrong, and the frame rate, before the parameters: seen without scrolling
  const ImVec2 errorsTop = ImGui::GetCursorScreenPos();
  if (!inputError.empty() || !refusedEntries_.empty() || !refused.empty()) {
    section(tr("input error"));
    for (const auto& [name, r] : refusedEntries_) wrapped(r.why, &kErrorColour);
    for (const auto& [name, r] : refused)
      wrapped(trf("%s (still drawn with '%s')", r.why.c_str(), r.drawn.c_str()), &kErrorColour);
    if (!inputError.empty()) wrapped(inputError, &kErrorColour);
  }
  if (!notice_.empty()) wrapped(notice_, &kWarningColour);
  for (const auto& n : s.inputNotes) wrapped(n.label + ": " + n.text, &kWarningColour);
  for (const auto& e : s.errors) {
    section(tr("shader error (last good program still running)"));
    wrapped(e, &kErrorColour);
  }
  rects_["(errors)"] = {errorsTop, ImVec2(errorsTop.x + width(), ImGui::GetCursorScreenPos().y)};
  ImGui::Separator();
  rateShown_ = status.fps > 0;
  if (rateShown_)
    ImGui::TextUnformatted(seen(trf("%.1f fps   %.2f ms a frame   CPU %.2f ms", status.fps, status.frameMs, status.cpuMs)));
  else
    ImGui::TextDisabled("%s", seen(tr("idle: redrawn only when something changes")));
  rects_["(cost)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};

  bool changed = relabelled;  // the notes are written again, in the new language
  section(tr("parameters"));
  changed |= table(info.id, "", p, refused);
  if (ImGui::Button(seen(tr("reset to defaults")))) p.reset(), forget(), changed = true;
  rects_["(reset)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (p.has("time")) {
    ImGui::SameLine();
    ImGui::Checkbox(seen(tr("play (advance time)")), &playing_);
  }
  for (const auto& [group, heading] : {std::pair<std::string, std::string>{"light", "light and material"},
                                       {"camera", "camera (drag and wheel in the picture)"}}) {
    bool any = false;
    for (const auto& d : p.decls()) any |= d.group == group;
    if (any && ImGui::CollapsingHeader(seen(tr(heading)))) changed |= table(info.id, group, p, refused);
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
  ImGui::PopStyleColor(2);
  ImGui::End();
  return changed;
}

}  // namespace cglab
