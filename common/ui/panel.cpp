#include "common/ui/panel.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/assets/assets.h"

namespace cglab {

namespace {
void section(const char* label) {  // ImGui 1.86 has no SeparatorText
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextDisabled("%s", label);
}
}  // namespace

bool Panel::widget(const ParamDecl& d, ParamSet& p) {
  const char* name = d.name.c_str();
  if (d.isText()) {  // an asset name or a file path, taken when Enter is pressed
    char buf[1024];
    std::snprintf(buf, sizeof buf, "%s", p.str(d.name).c_str());
    const bool changed = ImGui::InputText(name, buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue);
    rects_[d.name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", d.doc.c_str(), d.rangeText().c_str());
    if (!changed) return false;
    // empty is "none" where the parameter allows it (ParamSet::set refuses it elsewhere); a name that is
    // neither an asset nor an existing file is refused here, so the last good value keeps rendering
    const std::string text = buf;
    try {
      if (!text.empty() && !findAsset(text) && !findGeneratedAsset(text) && !std::filesystem::exists(text))
        throw InputError("parameter '" + d.name + "': no asset or file '" + text + "'; give " + d.rangeText());
      p.set(d.name, text);
      entryError_.clear();
      return true;
    } catch (const InputError& e) {
      entryError_ = e.what();
      return false;
    }
  }
  std::array<double, 3> v = p.value(d.name);
  const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (d.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  bool changed = false;
  switch (d.type) {
    case ParamType::Float:
      changed = ImGui::SliderScalar(name, ImGuiDataType_Double, &v[0], &d.min, &d.max, "%.4g", flags);
      break;
    case ParamType::Int: {
      int x = int(v[0]), lo = int(d.min), hi = int(d.max);
      changed = ImGui::SliderInt(name, &x, lo, hi, "%d", flags);
      v[0] = x;
      break;
    }
    case ParamType::Bool: {
      bool x = v[0] != 0;
      changed = ImGui::Checkbox(name, &x);
      v[0] = x;
      break;
    }
    case ParamType::Enum: {
      int x = int(v[0]);
      changed = ImGui::Combo(
          name, &x,
          [](void* data, int k, const char** out) {
            *out = static_cast<const ParamDecl*>(data)->choices[size_t(k)].c_str();
            return true;
          },
          const_cast<ParamDecl*>(&d), int(d.choices.size()));
      v[0] = x;
      break;
    }
    case ParamType::Vec3:
      changed = ImGui::SliderScalarN(name, ImGuiDataType_Double, v.data(), 3, &d.min, &d.max, "%.3g", flags);
      break;
    case ParamType::Image: case ParamType::Mesh: break;  // handled above
  }
  rects_[d.name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s%s%s", d.doc.c_str(), d.unit.empty() ? "" : "\nunit: ", d.unit.c_str());
  if (changed) p.setValue(d.name, v);
  return changed;
}

bool Panel::draw(const std::vector<StepInfo>& stepList, int& current, ParamSet& p, const FrameStats& s,
                 const PanelStatus& status, const std::vector<Note>& notes, const std::string& inputError) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - kWidth, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kWidth, display.y), ImGuiCond_Always);
  ImGui::Begin("CG Lab", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(-130);

  const bool switching = ImGui::BeginCombo("step", (stepList[size_t(current)].id + "  " + stepList[size_t(current)].slug).c_str());
  rects_["(step)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (switching) {
    for (size_t k = 0; k < stepList.size(); ++k) {
      if (ImGui::Selectable((stepList[k].id + "  " + stepList[k].slug).c_str(), int(k) == current)) current = int(k);
      rects_["(step) " + stepList[k].id] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
    }
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", stepList[size_t(current)].title.c_str());
  // input errors first, where they are seen: the view is what the parameters gave before
  if (!inputError.empty() || !entryError_.empty()) {
    section("input error");
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.35f, 0.35f, 1));
    if (!entryError_.empty()) ImGui::TextWrapped("%s", entryError_.c_str());
    if (!inputError.empty()) ImGui::TextWrapped("%s", inputError.c_str());
    ImGui::PopStyleColor();
  }

  bool changed = false;
  section("parameters");
  for (const auto& d : p.decls()) changed |= widget(d, p);
  if (ImGui::Button("reset to defaults")) p.reset(), changed = true;
  rects_["(reset)"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (p.has("time")) {
    ImGui::SameLine();
    ImGui::Checkbox("play (advance time)", &playing_);
  }

  section("cost of this frame");
  if (status.fps > 0)
    ImGui::Text("%.1f fps   %.2f ms a frame   CPU %.2f ms", status.fps, status.frameMs, status.cpuMs);
  else
    ImGui::TextDisabled("idle: redrawn only when something changes");
  ImGui::Text("vertices %zu   triangles %zu", s.vertices, s.triangles);
  ImGui::Text("buffers %.1f KiB   textures %.1f KiB", s.bufferBytes / 1024.0, s.textureBytes / 1024.0);

  ImGui::Spacing();
  measuredOpen_ = ImGui::CollapsingHeader("measured", ImGuiTreeNodeFlags_DefaultOpen);
  if (measuredOpen_) {
    if (status.measuredAgoS < 0)
      ImGui::TextDisabled("measuring...");
    else
      ImGui::TextDisabled("one frame in %.1f s is measured (%.1f s ago), GPU %.2f ms", kSampleS,
                          status.measuredAgoS, status.gpuMs);
    for (const auto& n : notes) {
      if (n.warning) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.6f, 0.2f, 1));
      ImGui::TextWrapped("%s: %s", n.label.c_str(), n.text.c_str());
      if (n.warning) ImGui::PopStyleColor();
    }
  }
  for (const auto& e : s.errors) {
    section("shader error (last good program still running)");
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.35f, 0.35f, 1));
    ImGui::TextWrapped("%s", e.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return changed;
}

}  // namespace cglab
