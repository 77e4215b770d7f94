// The ImGui panel, in English or Chinese (common/i18n/text.h): the step switcher and the language, any error
// and the frame rate first, a row per parameter of the step (display name, the lecture's name, widget), the
// shared light and camera parameters folded, the step's measured notes. ImGui only: no window system, so
// tests drive it headless.
#pragma once

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <imgui.h>

#include "common/lesson/last_good.h"
#include "common/lesson/render.h"

namespace cglab {

// How fast the window draws, smoothed over about half a second, and when its measurement was taken.
struct PanelStatus {
  double fps = 0, frameMs = 0, cpuMs = 0;  // 0 fps: idle, nothing redrawn since the last change
  double measuredAgoS = -1;                 // age of the measurement the notes show; -1: none yet
  double gpuMs = 0;                         // of that measured frame
};

class Panel {
 public:
  // Draws the panel docked at the right of a display of the given size. `current` is the index of the
  // shown step in `stepList`; the switcher may change it. Returns true when a parameter changed.
  // `inputError`: why the frame could not be drawn at all (a default asset that does not read), and `refused`
  // the values drawn from the last good one instead (LastGood: a text file named .png): shown at the top under
  // "input error", with the entries the panel refused itself (a path that does not exist, a number that is not
  // one); the field keeps what was typed, the reason under it. Errors and the frame rate come before the
  // parameters, so they are seen without scrolling.
  bool draw(const std::vector<StepInfo>& stepList, int& current, ParamSet& p, const FrameStats& stats,
            const PanelStatus& status, const std::vector<Note>& notes, const std::string& inputError = {},
            const std::map<std::string, LastGood::Refusal>& refused = {});
  // Whether the "measured" section is open: the window measures frames only while it is.
  bool measuredOpen() const { return measuredOpen_; }
  static constexpr double kSampleS = 0.5;  // the window measures a frame at most this often
  // The message of each entry the panel refused (parameter -> why), and the notice of the last value typed out
  // of its range ("a: 5 → 2 (range [-2, 2])"), or "".
  std::map<std::string, std::string> entryErrors() const;
  const std::string& notice() const { return notice_; }
  void notify(std::string text) { notice_ = std::move(text); }  // a line of the window's (a dropped file's)
  // A value typed into a field, checked before it replaces the last good one; true: set (panel.cpp)
  bool take(const ParamDecl& d, const std::string& text, ParamSet& p);
  // Every value typed into a field, in order, as the panel took it (for tests and the window's --panel-log).
  struct Entry {
    std::string param, typed;
    std::string used;  // the value set, canonical text
    bool taken;
  };
  const std::vector<Entry>& entries() const { return entries_; }
  // The tooltip of the last frame ("" for none), and whether it showed a frame rate (else the idle line).
  const std::string& tooltip() const { return tooltip_; }
  bool rateShown() const { return rateShown_; }
  // Screen rectangle of each parameter's widget in the last drawn frame (for tests and screenshots), and of
  // the step switcher "(step)", its open list's entries "(step) 10.2", the button "(reset)", the language
  // switch "(language)", the frame-rate line "(cost)" and the errors "(errors)".
  struct Rect {
    ImVec2 min, max;
  };
  const std::map<std::string, Rect>& widgetRects() const { return rects_; }
  const std::map<std::string, Rect>& labelRects() const { return labelRects_; }  // a parameter's label and name
  // For a step with a `time` parameter: whether the window should advance it every frame.
  bool playing() const { return playing_; }
  static constexpr float kWidth = 380;  // panel width in pixels at scale 1
  // The panel `scale` times its size at 96 dpi (glfw_context.h, contentScale): its width, its columns and
  // ImGui's style (paddings, spacings, roundings) scaled, the font set to match (UiFont::setScale).
  void setScale(float scale);
  float scale() const { return scale_; }
  float width() const { return std::round(kWidth * scale_); }  // in whole pixels
  void toggleHelp() { helpShown_ = !helpShown_; }
  bool helpShown() const { return helpShown_; }
  // Characters the panel drew that the font atlas lacks (a typed or pasted path, say): the window adds them
  // to the atlas (UiFont::add). Cleared by the call.
  std::set<ImWchar> takeMissingGlyphs() { return std::move(missing_); }

 private:
  bool widget(const std::string& step, const ParamDecl& d, ParamSet& p, const LastGood::Refusal* refused);
  void forget() { refusedEntries_.clear(), editing_.clear(), notice_.clear(); }  // the entries of values now gone
  bool typed(const ParamDecl& d, ParamSet& p);  // the field of a number being typed (Ctrl+click); true: taken
  bool table(const std::string& step, const std::string& group, ParamSet& p,
             const std::map<std::string, LastGood::Refusal>& refused);
  const char* seen(const std::string& text);
  void tooltip(const std::string& text);  // shown this frame, and noted  // notes the glyphs the atlas lacks; returns text
  void wrapped(const std::string& text, const ImVec4* colour = nullptr);
  std::map<std::string, Rect> rects_, labelRects_;
  bool playing_ = false, measuredOpen_ = true, helpShown_ = false;
  struct Refused {
    std::string typed, why;
  };
  std::map<std::string, Refused> refusedEntries_;  // parameter -> the entry the panel refused, kept in its field
  std::string editing_;    // the number being typed (Ctrl+click on its slider), "" for none
  bool focusEdit_ = false;  // its field takes the keyboard in the next frame
  char editText_[256] = {};
  std::string editStart_;  // the text the field began with: unchanged, nothing is taken
  std::string notice_;
  std::vector<Entry> entries_;
  std::string tooltip_;
  bool rateShown_ = false;
  float scale_ = 1;
  std::set<ImWchar> missing_;
};

}  // namespace cglab
