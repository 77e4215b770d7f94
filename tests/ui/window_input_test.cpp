// The window a student cannot break, under Xvfb with xdotool: a bad value keeps the last good picture, a
// typed value says what was used, Enter right after typing is never lost, the values are kept across runs,
// a tooltip ends when the pointer leaves, and a resize is measured again.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "tests/support.h"
#include "tests/xwd.h"

using namespace cglab;
using namespace cglab::test;

namespace {

struct WindowRun {
  int rc = -1;
  nlohmann::json panel;   // what its panel showed last (--panel-log)
  nlohmann::json frames;  // every frame it drew (--frame-log)
};

// `cglab run ARGS` under Xvfb (a screen of `screen`), with `script` run beside it once the window shows and has
// the keyboard (shell commands on the same display: xdotool, xwd); the window ends by the script, --seconds or
// --frames. With no script nothing waits for the window to show (one of a few frames may be gone before it would).
WindowRun runWindow(const std::string& name, const std::string& args, const std::string& script,
                    const std::string& env = "CGLAB_LANG=zh", const std::string& screen = "1280x720x24") {
  const std::filesystem::path dir = scratchDir("window_input");
  const std::string panel = (dir / (name + ".panel.json")).string(), frames = (dir / (name + ".frames.json")).string();
  std::filesystem::remove(panel), std::filesystem::remove(frames);
  // the user's own state file never: off unless `env` names one
  const std::string shell = "CGLAB_STATE=off " + env + " " CGLAB_BINARY " run " + args + " --panel-log " + panel + " --frame-log " + frames +
                            " > /dev/null & pid=$!; " +
                            (script.empty() ? "" : "timeout 120 xdotool search --sync --onlyvisible --name \"CG Lab\" windowfocus %1 "
                                                   "> /dev/null || { kill $pid; exit 3; }; sleep 2; " + script + "; ") +
                            "wait $pid";
  std::string quoted;  // one single-quoted word: each ' in it closed, escaped, reopened
  for (char c : shell) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string cmd = "xvfb-run -a -s '-screen 0 " + screen + "' sh -c '" + quoted + "'";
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

// The centre of a widget, as xdotool's "mousemove X Y", from the panel of a run that showed it.
std::string at(const nlohmann::json& panel, const std::string& widget) {
  const auto& r = panel["widgets"][widget];
  EXPECT_TRUE(r.is_array()) << "no widget " << widget;
  if (!r.is_array()) return "mousemove 0 0";
  return "mousemove " + std::to_string(int((r[0].get<double>() + r[2].get<double>()) / 2)) + " " +
         std::to_string(int((r[1].get<double>() + r[3].get<double>()) / 2));
}

// The panel of STEP as it first shows, in Chinese: where its widgets are before anything is typed.
nlohmann::json layout(const std::string& step) { return runWindow("layout_" + step, step + " --seconds 3", "").panel; }

std::string xwd(const std::string& name) { return (scratchDir("window_input") / (name + ".xwd")).string(); }

// The scene's pixels (left of the panel) of two X screens: how many values differ.
size_t sceneDifferences(const std::string& a, const std::string& b) {
  const Image x = readXwd(a), y = readXwd(b);
  EXPECT_EQ(x.width, y.width);
  EXPECT_EQ(x.height, y.height);
  if (x.width != y.width || x.height != y.height || x.width < 900) return ~size_t(0);
  size_t n = 0;
  for (int row = 0; row < x.height; ++row)
    for (int col = 0; col < 900 * 3; ++col) n += x.pixels[size_t(row) * x.width * 3 + col] != y.pixels[size_t(row) * y.width * 3 + col];
  return n;
}

// A file typed into a field with xdotool: a click in it, Ctrl+A, the text, Enter 20 ms after.
std::string typeInto(const nlohmann::json& panel, const std::string& field, const std::string& text) {
  return "xdotool " + at(panel, field) + " click 1 sleep 0.3 key ctrl+a type '" + text + "'; xdotool sleep 0.02 key Return sleep 2";
}

// A number typed into a slider: Ctrl+click, the text, Enter 20 ms after.
std::string typeNumber(const nlohmann::json& panel, const std::string& slider, const std::string& text) {
  return "xdotool " + at(panel, slider) + " keydown ctrl click 1 keyup ctrl sleep 0.3 type '" + text +
         "'; xdotool sleep 0.02 key Return sleep 0.3";
}

// The X screen into `file` once the window has stopped drawing: two shots half a second apart that are equal
// (a slow build, the sanitizers', may still be drawing its first frames; at most 30 s).
std::string stillScreen(const std::string& file) {
  return "n=0; xwd -root -silent > " + file + "; while [ $n -lt 60 ]; do sleep 0.5; xwd -root -silent > " + file +
         ".next; cmp -s " + file + " " + file + ".next && break; mv " + file + ".next " + file + "; n=$((n+1)); done";
}

// A file that is no image typed into normal_map, and a broken OBJ into mesh: the scene keeps every pixel, the
// field keeps what was typed, and the reason is shown in the panel's language.
void expectPictureKept(const std::string& field, const std::string& file, const std::string& zhReason) {
  const nlohmann::json panel = layout("10.2");
  const std::string before = xwd(field + "_before"), after = xwd(field + "_after");
  const WindowRun run = runWindow("bad_" + field, "10.2 --seconds 120",
                                  stillScreen(before) + "; " + typeInto(panel, field, file) + "; " + stillScreen(after) +
                                      "; xdotool key ctrl+q");
  ASSERT_EQ(run.rc, 0);
  EXPECT_EQ(sceneDifferences(before, after), 0u) << "the scene changed with a value that cannot be drawn";
  EXPECT_EQ(run.panel["values"][field], file) << "the field does not show what was typed";
  ASSERT_TRUE(run.panel["refused"].contains(field)) << run.panel.dump(2);
  const std::string why = run.panel["refused"][field]["why"];
  EXPECT_NE(why.find(file), std::string::npos) << why;
  EXPECT_NE(why.find(zhReason), std::string::npos) << "not in Chinese: " << why;
}

}  // namespace

TEST(Window, ANonImageInNormalMapLeavesThePictureAndSaysWhy) {
  const std::string fake = writeScratchFile("window_input", "fake.png", "not an image\n");
  expectPictureKept("normal_map", fake, "无法读取");
}

TEST(Window, ABrokenObjInMeshLeavesThePictureAndSaysWhy) {
  const std::string broken = writeScratchFile("window_input", "broken.obj", "v 0 0 0\nv 1 0\nf 1 2 3\n");
  expectPictureKept("mesh", broken, "需要 3 个数");
}

// Enter 20 ms after the last character typed, 20 times: every value is taken, in order (ImGui 1.86 reads a key
// once a frame; the window queues the events, so a press and release between two frames both reach it). Then 5
// into `a` (range [-2, 2]): 2 is used, and the notice says so.
TEST(Window, EnterRightAfterTypingIsTakenAndAValueOutOfRangeSaysWhatWasUsed) {
  const nlohmann::json panel = layout("10.1");
  std::string script;
  for (int k = 1; k <= 20; ++k) script += typeNumber(panel, "a", "0." + std::to_string(k) + "1") + "; ";
  script += typeNumber(panel, "a", "5") + "; sleep 1; xdotool key ctrl+q";
  const WindowRun run = runWindow("enter", "10.1 --seconds 90", script);
  ASSERT_EQ(run.rc, 0);
  const auto& entries = run.panel["entries"];
  ASSERT_EQ(entries.size(), 21u) << entries.dump(1);
  for (int k = 1; k <= 20; ++k) EXPECT_EQ(entries[size_t(k - 1)]["used"], "0." + std::to_string(k) + "1") << "try " << k;
  EXPECT_EQ(entries[20]["typed"], "5");
  EXPECT_EQ(entries[20]["used"], "2");
  EXPECT_EQ(run.panel["values"]["a"], "2");
  EXPECT_EQ(run.panel["notice"], "a：5 → 2（范围 [-2, 2]）");
}

// Text that is no number is refused with the reason, never silently: the value stays.
TEST(Window, TextThatIsNoNumberIsRefusedWithAMessage) {
  const nlohmann::json panel = layout("10.1");
  const WindowRun run = runWindow("abc", "10.1 --seconds 60", typeNumber(panel, "a", "abc") + "; sleep 1; xdotool key ctrl+q");
  ASSERT_EQ(run.rc, 0);
  EXPECT_EQ(run.panel["values"]["a"], panel["values"]["a"]);
  ASSERT_TRUE(run.panel["entry_errors"].contains("a")) << run.panel.dump(2);
  EXPECT_NE(run.panel["entry_errors"]["a"].get<std::string>().find("不是数"), std::string::npos) << run.panel["entry_errors"]["a"];
}

// Values set, then quit (Esc with nothing open), then the window again: they are there;
// --fresh starts from the defaults; a run with --frames neither reads nor writes the state file.
TEST(Window, ValuesSetAreThereAfterQuittingAndStartingAgain) {
  const std::string state = (scratchDir("window_input") / "state" / "window.toml").string();
  std::filesystem::remove_all(std::filesystem::path(state).parent_path());
  const std::string env = "CGLAB_LANG=zh CGLAB_STATE=" + state;
  const nlohmann::json panel = layout("10.1");
  const WindowRun set = runWindow("state_set", "10.1 --seconds 60", typeNumber(panel, "a", "0.75") + "; sleep 1; xdotool key Escape", env);
  ASSERT_EQ(set.rc, 0);
  EXPECT_EQ(set.panel["values"]["a"], "0.75");
  ASSERT_TRUE(std::filesystem::exists(state)) << "no state file written at quit";
  const WindowRun again = runWindow("state_again", "10.1 --seconds 4", "", env);
  EXPECT_EQ(again.panel["values"]["a"], "0.75") << "the value set was not kept";
  const WindowRun fresh = runWindow("state_fresh", "10.1 --fresh --seconds 4", "", env);
  EXPECT_EQ(fresh.panel["values"]["a"], panel["values"]["a"]) << "--fresh did not start from the defaults";
  const WindowRun frames = runWindow("state_frames", "10.1 --frames 5", "", env);
  EXPECT_EQ(frames.panel["values"]["a"], panel["values"]["a"]) << "a run with --frames read the state file";
}

// The pointer on a slider shows its tooltip; once it leaves the window the tooltip goes, and the frame-rate
// line gives way to the idle line (it does not stay frozen at the last rate).
TEST(Window, NoTooltipAfterThePointerLeaves) {
  const nlohmann::json panel = layout("10.1");
  const std::string screen = "1600x900x24";  // room outside the 1280x720 window
  const WindowRun hovering = runWindow("hovering", "10.1 --seconds 60", "xdotool " + at(panel, "b") + " sleep 1.5 key ctrl+q",
                                       "CGLAB_LANG=zh", screen);
  EXPECT_NE(hovering.panel["tooltip"], "") << "no tooltip on the slider: the test cannot see one go";
  const WindowRun left = runWindow("left", "10.1 --seconds 60",
                                   "xdotool " + at(panel, "b") + " sleep 1.5 mousemove 1500 850 sleep 2 key ctrl+q",
                                   "CGLAB_LANG=zh", screen);
  EXPECT_EQ(left.panel["tooltip"], "") << "the tooltip stayed after the pointer left";
  EXPECT_FALSE(left.panel["rate_shown"]) << "the frame-rate line stayed on a window that no longer draws";
}

// A resized window is measured again: more measurements reach the panel than in the same run without it.
TEST(Window, AResizeIsMeasuredAgain) {
  auto measurements = [](const WindowRun& run) {
    size_t n = 0;
    for (const auto& f : run.frames) n += f["measured"].is_string();
    return n;
  };
  const WindowRun still = runWindow("still", "10.1 --seconds 8", "sleep 2");
  const WindowRun resized = runWindow("resized", "10.1 --seconds 8", "xdotool search --name \"CG Lab\" windowsize %1 1100 700; sleep 2");
  EXPECT_GT(measurements(resized), measurements(still)) << "the measured section kept the counts of the old size";
}
