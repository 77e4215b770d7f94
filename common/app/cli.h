// The `cglab` command line (docs/architecture.md). Exit status: 0 done, 2 bad input, 1 internal failure.
#pragma once

#include <string>
#include <vector>

namespace cglab {

int runCli(const std::vector<std::string>& args);

// Subcommands implemented elsewhere in common/.
struct WindowOptions {
  std::string step;  // "" = the launcher
  std::vector<std::string> sets;
  int frames = 0;          // > 0: exit after this many frames, every one drawn
  std::string screenshot;  // with frames: the window saved after the last
  double seconds = 0;       // > 0: close the window after this many seconds
  std::string frameLog;    // every frame drawn as JSON, written at exit (FrameLogEntry in window.cpp)
  std::string panelLog;    // what the panel showed in its last frame, as JSON, written at exit (writePanelLog)
  bool fresh = false;      // start from the defaults, not from the values the window kept (common/app/window_state.h)
};
int runWindow(const WindowOptions& options);  // app/window.cpp
// The benchmarks named (all when none); their measured series into `seriesPath` when given, and with `json` on
// standard output instead of the tables.
int runBench(const std::vector<std::string>& steps, const std::string& seriesPath = "", bool json = false);  // measure/bench.cpp
int runExport(const std::string& manifest, const std::string& dir);  // app/export.cpp

// Parses "WxH"; throws InputError naming the option.
void parseSize(const std::string& text, int& w, int& h);

}  // namespace cglab
