// The lesson runtime alone (docs/architecture.md, "Two libraries"): the window of `cglab run`, linked from
// cglab_lesson and the chapters' steps and nothing of the commands, as the browser build links them. It has no
// image codec: a step that reads a map says so in its panel. tests/ui/lesson_alone_test.cpp runs it.
//   lesson_window STEP [--set NAME=VALUE]... [--frames N] [--seconds S] [--panel-log F] [--frame-log F]
#include <cstdio>
#include <exception>
#include <string>

#include "common/lesson/window.h"
#include "common/params/params.h"

int main(int argc, char** argv) {
  cglab::WindowOptions w;
  w.fresh = true;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const bool valued = k + 1 < argc;
    if (a == "--set" && valued) w.sets.push_back(argv[++k]);
    else if (a == "--frames" && valued) w.frames = std::stoi(argv[++k]);
    else if (a == "--seconds" && valued) w.seconds = std::stod(argv[++k]);
    else if (a == "--panel-log" && valued) w.panelLog = argv[++k];
    else if (a == "--frame-log" && valued) w.frameLog = argv[++k];
    else if (a[0] != '-' && w.step.empty()) w.step = a;
    else {
      std::fprintf(stderr, "lesson_window: unknown argument '%s'; see the usage at the top of tests/lesson/lesson_window.cpp\n", a.c_str());
      return 2;
    }
  }
  try {
    return cglab::runWindow(w);
  } catch (const cglab::InputError& e) {
    std::fprintf(stderr, "lesson_window: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lesson_window: %s\n", e.what());
    return 1;
  }
}
