// The ImGui panel: a widget per parameter (from its declaration), the step switcher, the frame's cost
// and the step's measured notes, and shader errors. ImGui only: no window system, so tests drive it
// headless.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <imgui.h>

#include "common/app/render.h"

namespace cglab {

class Panel {
 public:
  // Draws the panel docked at the right of a display of the given size. `current` is the index of the
  // shown step in `stepList`; the switcher may change it. Returns true when a parameter changed.
  // `inputError`: why the frame could not be drawn from the parameters (a corrupt image, say), shown at
  // the top under "input error", with the error of an entry the panel refused (a path that does not exist).
  bool draw(const std::vector<StepInfo>& stepList, int& current, ParamSet& p, const FrameStats& stats,
            const std::vector<Note>& notes, const std::string& inputError = {});
  const std::string& entryError() const { return entryError_; }  // the last refused entry's message, or ""
  // Screen rectangle of each parameter's widget in the last drawn frame (for tests and screenshots), and of
  // the step switcher "(step)", its open list's entries "(step) 10.2" and the button "(reset)".
  struct Rect {
    ImVec2 min, max;
  };
  const std::map<std::string, Rect>& widgetRects() const { return rects_; }
  // For a step with a `time` parameter: whether the window should advance it every frame.
  bool playing() const { return playing_; }
  static constexpr float kWidth = 380;  // panel width in pixels

 private:
  bool widget(const ParamDecl& d, ParamSet& p);
  std::map<std::string, Rect> rects_;
  bool playing_ = false;
  std::string entryError_;
};

}  // namespace cglab
