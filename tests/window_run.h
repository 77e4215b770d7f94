// Runs of the real window under Xvfb for the window tests: what its panel showed, every frame it drew, and
// the X screen once it has stopped drawing.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support.h"
#include "tests/xwd.h"

namespace cglab::test {

struct WindowRun {
  int rc = -1;
  nlohmann::json panel;   // what its panel showed last (--panel-log)
  nlohmann::json frames;  // every frame it drew (--frame-log)
};

// `cglab run ARGS` under Xvfb (a screen of `screen`), with `script` run beside it once the window shows and has
// the keyboard (shell commands on the same display: xdotool, xwd); the window ends by the script, --seconds or
// --frames. With no script nothing waits for the window to show (one of a few frames may be gone before it would).
// `program` runs in place of `cglab run` where given (the lesson runtime alone, tests/lesson/lesson_window.cpp);
// `before`, shell commands on the display, before the window starts (xrdb: the X resources it reads).
inline WindowRun runWindow(const std::string& name, const std::string& args, const std::string& script,
                           const std::string& env = "CGLAB_LANG=zh", const std::string& screen = "1280x720x24",
                           const std::string& program = CGLAB_BINARY " run", const std::string& before = "") {
  const std::filesystem::path dir = scratchDir("window_input");
  const std::string panel = (dir / (name + ".panel.json")).string(), frames = (dir / (name + ".frames.json")).string();
  std::filesystem::remove(panel), std::filesystem::remove(frames);
  // the user's own state file never: off unless `env` names one
  const std::string shell = (before.empty() ? "" : before + "; ") + "CGLAB_STATE=off " + env + " " + program + " " + args +
                            " --panel-log " + panel + " --frame-log " + frames +
                            " > /dev/null & pid=$!; " +
                            (script.empty() ? "" : "timeout 120 xdotool search --sync --onlyvisible --name \"CG Lab\" windowfocus %1 "
                                                   "> /dev/null || { kill $pid; exit 3; }; sleep 2; " + script + "; ") +
                            "wait $pid";
  std::string quoted;  // one single-quoted word: each ' in it closed, escaped, reopened
  for (char c : shell) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string cmd = xvfbRun(screen) + " sh -c '" + quoted + "'";
  WindowRun run;
  run.rc = std::system(cmd.c_str());
  EXPECT_EQ(run.rc, 0) << cmd << (WEXITSTATUS(run.rc) == 3 ? "\n(no window showed within 120 s)" : "");
  if (!std::filesystem::exists(panel) || !std::filesystem::exists(frames)) {
    ADD_FAILURE() << "the window wrote no panel or frame log: " << cmd;
    return run;
  }
  run.panel = nlohmann::json::parse(std::ifstream(panel));
  run.frames = nlohmann::json::parse(std::ifstream(frames));
  return run;
}

inline std::string xwd(const std::string& name) { return (scratchDir("window_input") / (name + ".xwd")).string(); }

// The scene's pixels (left of the panel) of two X screens: how many values differ.
inline size_t sceneDifferences(const std::string& a, const std::string& b) {
  const Image x = readXwd(a), y = readXwd(b);
  EXPECT_EQ(x.width, y.width);
  EXPECT_EQ(x.height, y.height);
  if (x.width != y.width || x.height != y.height || x.width < 900) return ~size_t(0);
  size_t n = 0;
  for (int row = 0; row < x.height; ++row)
    for (int col = 0; col < 900 * 3; ++col) n += x.pixels[size_t(row) * x.width * 3 + col] != y.pixels[size_t(row) * y.width * 3 + col];
  return n;
}

// The X screen into `file` once the window has stopped drawing: two shots half a second apart that are equal
// (a slow build, the sanitizers', may still be drawing its first frames; at most 30 s).
inline std::string stillScreen(const std::string& file) {
  return "n=0; xwd -root -silent > " + file + "; while [ $n -lt 60 ]; do sleep 0.5; xwd -root -silent > " + file +
         ".next; cmp -s " + file + " " + file + ".next && break; mv " + file + ".next " + file + "; n=$((n+1)); done";
}

}  // namespace cglab::test
