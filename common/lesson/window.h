// The window a student runs, `cglab run`: the steps drawn with their panel (common/lesson/window.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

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
  bool remember = true;    // keep the values set when it closes (the browser's page keeps them in its address)
  bool canQuit = true;     // Esc and Ctrl+Q close it (a browser's page has nowhere to go back to)
};

struct StepInfo;
class ParamSet;

// The window, a frame at a time: runWindow loops until it is done; the browser's page (common/web/main.cpp)
// calls frame() once per animation frame instead, the browser owning the loop.
class Window {
 public:
  explicit Window(const WindowOptions& options);  // opens it; throws InputError for a bad step or value
  ~Window();
  bool frame();       // events taken, a frame drawn if something changed; false: done (closed, --frames, --seconds)
  bool drew() const;  // the last frame() drew
  void finish();      // the logs and the values kept written (after the last frame)
  const StepInfo& shownStep() const;
  ParamSet& shownParams();
  void changed();                         // the shown values were changed from outside: drawn again
  void notify(const std::string& text);   // a line for the panel (a value the page's address could not set)
  void open(const std::string& path);     // a file for the shown step, as if dropped on the window
  void select(const std::string& step);   // shows that step ("10.1" or its slug); InputError for no such step
  // The scene's pixels (RGB8, top row first) as the frame drawn last left them in the back buffer
  std::vector<unsigned char> scene(int& width, int& height) const;
  nlohmann::json panelLog() const;        // what --panel-log writes
 private:
  struct Loop;
  std::unique_ptr<Loop> loop_;
};
int runWindow(const WindowOptions& options);

}  // namespace cglab
