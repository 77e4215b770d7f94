// The window a student cannot break, under Xvfb with xdotool: a bad value keeps the last good picture, a
// typed value says what was used, Enter right after typing is never lost, the values are kept across runs,
// a tooltip ends when the pointer leaves, a resize is measured again, and a dense screen gets a panel of its size.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "common/lesson/step.h"
#include "tests/support.h"
#include "tests/window_run.h"

using namespace cglab;
using namespace cglab::test;

namespace {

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

// A file typed into a field with xdotool: a click in it, Ctrl+A, the text, Enter 20 ms after.
std::string typeInto(const nlohmann::json& panel, const std::string& field, const std::string& text) {
  return "xdotool " + at(panel, field) + " click 1 sleep 0.3 key ctrl+a type '" + text + "'; xdotool sleep 0.02 key Return sleep 2";
}

// A number typed into a slider: Ctrl+click, the text, Enter 20 ms after.
std::string typeNumber(const nlohmann::json& panel, const std::string& slider, const std::string& text) {
  return "xdotool " + at(panel, slider) + " keydown ctrl click 1 keyup ctrl sleep 0.3 type '" + text +
         "'; xdotool sleep 0.02 key Return sleep 0.3";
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
// line gives way to the idle line (it does not stay frozen at the last rate). The idle line is judged on the
// frame the window stopped at before Ctrl+Q: the key itself draws a few frames again (Ctrl comes before Q),
// and these may show the rate of their own short run.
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
  // the quiet second before the key: the 2 s slept after the pointer left, less the frames that took its leave
  const nlohmann::json& frames = left.frames;
  size_t stopped = frames.size();
  for (size_t k = 1; k < frames.size(); ++k)
    if (frames[k]["t"].get<double>() - frames[k - 1]["t"].get<double>() >= 1.0) stopped = k - 1;
  ASSERT_LT(stopped, frames.size()) << "the window never stopped drawing for a second: " << frames.dump();
  const double quit = frames.back()["t"].get<double>() - frames[stopped + 1]["t"].get<double>();
  ASSERT_LT(quit, 0.5) << "the window drew for " << quit << " s after its last quiet second: that was not the key's "
                       << "frames, the window did not stop after the pointer left: " << frames.dump();
  EXPECT_FALSE(frames[stopped]["rate_shown"]) << "the frame-rate line stayed on a window that no longer draws: "
                                              << frames.dump();
}

// On a screen of twice the density (Xft.dpi: 192, a HiDPI laptop's desktop) the window opens twice as large in
// pixels, its panel laid out twice as large with the font rasterized at twice the size (sharp, not magnified):
// every widget where it is at 96 dpi, times two (expectPanelTwiceAsLarge); a click at 80 % of a slider sets 80 % of
// its range there too (the mouse lands where the panel sees it).
TEST(Window, OnATwiceDenseScreenThePanelIsTwiceAsLargeAndTakesClicks) {
  const nlohmann::json once = layout("10.1");
  const std::string dense = "echo Xft.dpi: 192 | xrdb -nocpp -merge", screen = "2600x1500x24";
  const WindowRun twice = runWindow("dense_layout", "10.1 --seconds 3", "", "CGLAB_LANG=zh", screen, CGLAB_BINARY " run", dense);
  ASSERT_EQ(twice.panel["scale"], 2.0) << "GLFW read no content scale from Xft.dpi (xrdb: Debian's x11-xserver-utils)";
  expectPanelTwiceAsLarge(once, twice.panel);
  // a click at 80 % of a's slider at either density: the same value, within a pixel of the slider at 96 dpi
  const ParamDecl decl = makeStep("10.1")->params()[0];
  ASSERT_EQ(decl.name, "a");
  auto clickAt80 = [&](const std::string& name, const nlohmann::json& panel, const std::string& before) {
    const auto& a = panel["widgets"]["a"];
    const int x = int(a[0].get<double>() + 0.8 * (a[2].get<double>() - a[0].get<double>()));
    const int y = int((a[1].get<double>() + a[3].get<double>()) / 2);
    const WindowRun run = runWindow(name, "10.1 --seconds 60", "xdotool mousemove " + std::to_string(x) + " " +
                                    std::to_string(y) + " click 1 sleep 1 key ctrl+q", "CGLAB_LANG=zh", screen,
                                    CGLAB_BINARY " run", before);
    return (std::stod(run.panel["values"]["a"].get<std::string>()) - decl.min) / (decl.max - decl.min);
  };
  const double pixel = 1 / (once["widgets"]["a"][2].get<double>() - once["widgets"]["a"][0].get<double>());
  const double atOnce = clickAt80("click", once, ""), atTwice = clickAt80("dense_click", twice.panel, dense);
  EXPECT_NEAR(atOnce, 0.8, 0.05) << "the click at 96 dpi did not set a";  // the handle's half width off 80 %
  EXPECT_NEAR(atTwice, atOnce, pixel) << "the click landed elsewhere on the dense screen";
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
