// The window a student runs, `cglab run`: the steps drawn with their panel (common/lesson/window.cpp).
#pragma once

#include <string>
#include <vector>

namespace cglab {

struct WindowOptions {
  std::string step;  // "" = the launcher
  std::vector<std::string> sets;
  int frames = 0;          // > 0: exit after this many frames, every one drawn
  std::string screenshot;  // with frames: the window saved after the last
  double seconds = 0;       // > 0: close the window after this many seconds
  std::string frameLog;    // every frame drawn as JSON, written at exit (FrameLogEntry in window.cpp)
  std::string panelLog;    // what the panel showed in its last frame, as JSON, written at exit (writePanelLog)
  bool fresh = false;      // start from the defaults, not from the values the window kept (common/lesson/window_state.h)
};
int runWindow(const WindowOptions& options);

}  // namespace cglab
