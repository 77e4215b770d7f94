// The ImGui panel driven headless with a simulated mouse, and the real window under Xvfb.
#include <gtest/gtest.h>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/ui/panel.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;

namespace {

// An ImGui context on the headless GL context, fed with a scripted mouse.
struct HeadlessImGui {
  HeadlessImGui() {
    Headless::get();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::GetIO().DisplaySize = ImVec2(1280, 720);
    ImGui_ImplOpenGL3_Init("#version 450");
  }
  ~HeadlessImGui() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
  }
  // One UI frame with the mouse at `pos`, button down or up; draws into `fb`.
  void frame(Panel& panel, std::vector<StepInfo>& infos, int& current, ParamSet& p, ImVec2 pos, bool down,
             gl::Framebuffer& fb) {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60;
    io.MousePos = pos;
    io.MouseDown[0] = down;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    panel.draw(infos, current, p, FrameStats{}, PanelStatus{}, {});
    ImGui::Render();
    fb.bind();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
};

}  // namespace

TEST(Panel, DraggingTheASliderChangesTheUniformAndTheImage) {
  HeadlessImGui ui;
  PreparedStep s = prepare("10.1", {});
  std::vector<StepInfo> infos = {s.step->info()};
  int current = 0;
  Panel panel;
  gl::Framebuffer uiFb(1280, 720), sceneFb(200, 150);
  Renderer& renderer = Headless::get().renderer();

  renderer.drawFrame(*s.step, s.params, sceneFb);
  const auto before = sceneFb.readColor();

  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, uiFb);  // lays out, records rects
  ASSERT_TRUE(panel.widgetRects().count("a"));
  const Panel::Rect r = panel.widgetRects().at("a");
  const float y = (r.min.y + r.max.y) / 2;
  const ImVec2 start(r.min.x + 0.5f * (r.max.x - r.min.x), y), end(r.min.x + 0.85f * (r.max.x - r.min.x), y);
  ui.frame(panel, infos, current, s.params, start, false, uiFb);  // hover
  ui.frame(panel, infos, current, s.params, start, true, uiFb);   // press
  ui.frame(panel, infos, current, s.params, end, true, uiFb);     // drag
  ui.frame(panel, infos, current, s.params, end, false, uiFb);    // release

  // the slider spans a's range [-2, 2]; 85 % across the grab area is near 1.4
  const double a = s.params.f("a");
  EXPECT_GT(a, 1.0);
  EXPECT_LT(a, 2.0);
  EXPECT_DOUBLE_EQ(s.params.f("b"), 100.0);  // nothing else moved

  renderer.drawFrame(*s.step, s.params, sceneFb);
  gl::Program& prog = renderer.resources().program(
      {"10_surface_detail/procedural_bump.vert", "10_surface_detail/procedural_bump.frag"}, s.params);
  float uniformA = 0;
  glGetUniformfv(prog.id(), prog.location("a"), &uniformA);
  EXPECT_FLOAT_EQ(uniformA, float(a));
  EXPECT_NE(sceneFb.readColor(), before);
}

TEST(Panel, StepSwitcherKeepsTheChosenStepAndParametersAreReset) {
  HeadlessImGui ui;
  PreparedStep s = prepare("10.1", {"a=1.5"});
  std::vector<StepInfo> infos = {s.step->info()};
  int current = 0;
  Panel panel;
  gl::Framebuffer fb(1280, 720);
  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, fb);
  EXPECT_EQ(current, 0);
  EXPECT_DOUBLE_EQ(s.params.f("a"), 1.5);  // drawing the panel changes nothing by itself
}

// The real window: GLFW on GLX under Xvfb, 30 frames, a screenshot with the panel in it.
TEST(Window, SmokeTestUnderXvfbShowsThePanel) {
  const std::string shot = std::string(CGLAB_TEST_TMP) + "/window.png";
  std::filesystem::remove(shot);
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x720x24' " CGLAB_BINARY " run 10.1 --frames 30 --screenshot " +
                          shot + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Image img = readImage(shot);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  auto px = [&](int x, int y, int c) { return img.pixels[(size_t(y) * img.width + x) * img.channels + c]; };
  // The panel is the right Panel::kWidth pixels: its title bar is ImGui's dark style's blue
  // (0.16, 0.29, 0.48), its body the window background (0.06), with text on it.
  const int x0 = 1280 - int(Panel::kWidth);
  int title = 0, text = 0;
  for (int x = x0 + 2; x < 1278; ++x) title += std::abs(px(x, 8, 2) - 0.48f) < 0.03f && std::abs(px(x, 8, 0) - 0.16f) < 0.03f;
  for (int y = 30; y < 400; ++y)
    for (int x = x0 + 2; x < 1278; ++x) text += px(x, y, 0) > 0.8f && px(x, y, 1) > 0.8f && px(x, y, 2) > 0.8f;
  EXPECT_GT(title, int(Panel::kWidth) / 2) << "no title bar of the panel";
  EXPECT_GT(text, 500) << "no text in the panel";
  // and the scene left of it: the gold torus
  int gold = 0;
  for (int y = 0; y < 720; y += 4)
    for (int x = 0; x < x0; x += 4) gold += px(x, y, 0) > px(x, y, 2) + 0.1f;
  EXPECT_GT(gold, 1000);

  // Same render path both ways: the window's scene equals a headless render of that size.
  const std::string file = std::string(CGLAB_TEST_TMP) + "/window_scene";
  const std::string render = CGLAB_BINARY " render 10.1 --size " + std::to_string(x0) + "x720 -o " + file + " > /dev/null";
  ASSERT_EQ(std::system(render.c_str()), 0);
  const Image headless = readImage(file + ".png");
  size_t differ = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < x0; ++x)
      for (int c = 0; c < 3; ++c)
        differ += px(x, y, c) != headless.pixels[(size_t(y) * headless.width + x) * 3 + c];
  EXPECT_EQ(differ, 0u) << "window and headless disagree";
}

namespace {

struct LoggedFrame {
  double at;
  bool continuous;
};

// `cglab run 10.1 --seconds S` under Xvfb, with `during` run beside it (a shell command, on the same display,
// started `afterS` seconds after the window appeared); the frames the window drew, from its --frame-log.
std::vector<LoggedFrame> windowFrames(const std::string& name, double seconds, const std::string& during = "",
                                      double afterS = 0, const std::string& env = "") {
  const std::string log = std::string(CGLAB_TEST_TMP) + "/" + name + ".json";
  std::filesystem::remove(log);
  std::string script = env + " " CGLAB_BINARY " run 10.1 --seconds " + std::to_string(seconds) + " --frame-log " + log +
                       " > /dev/null & ";
  if (!during.empty())
    script += "xdotool search --sync --name \"CG Lab\" > /dev/null; sleep " + std::to_string(afterS) + "; " + during + "; ";
  script += "wait $!";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x720x24' sh -c '" + script + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::vector<LoggedFrame> frames;
  for (const auto& f : nlohmann::json::parse(std::ifstream(log))) frames.push_back({f["t"], f["ms"].is_number()});
  return frames;
}

// The frames drawn after the window first slept for a second or more: what woke it up again.
size_t framesAfterSleeping(const std::vector<LoggedFrame>& frames) {
  for (size_t k = 1; k < frames.size(); ++k)
    if (frames[k].at - frames[k - 1].at >= 1) return frames.size() - k;
  return 0;
}

}  // namespace

// Nothing moves, nothing is typed, no file changes: after the first frames (ImGui settling, the one measured
// frame) the window sleeps instead of redrawing.
TEST(Window, GoesIdleWhenNothingChanges) {
  const auto frames = windowFrames("idle", 6);
  ASSERT_FALSE(frames.empty()) << "the window drew nothing";
  EXPECT_LE(frames.size(), 12u) << "it kept redrawing an unchanged picture";
  EXPECT_EQ(framesAfterSleeping(frames), 0u) << "it woke up with nothing changed";
  // the first frames compile both programs (measured and not): seconds on a loaded llvmpipe, then nothing
  EXPECT_LT(frames.back().at - frames.front().at, 3.0) << "it drew for longer than the first frames need";
}

// A shader saved while the window sleeps is rebuilt and drawn (the window wakes every 0.25 s to look).
TEST(Window, RedrawsWhenAShaderFileIsEdited) {
  const std::filesystem::path dir = std::string(CGLAB_TEST_TMP) + "/window_shaders";
  std::filesystem::remove_all(dir);
  std::filesystem::copy(std::string(CGLAB_SOURCE_DIR) + "/shaders", dir, std::filesystem::copy_options::recursive);
  const std::string edit = "echo // edited >> " + (dir / "10_surface_detail/procedural_bump.frag").string();
  const auto frames = windowFrames("edit", 9, edit, 4, "CGLAB_SHADER_DIR=" + dir.string());
  ASSERT_FALSE(frames.empty());
  EXPECT_GT(framesAfterSleeping(frames), 0u) << "no frame after the edit";
  EXPECT_LE(framesAfterSleeping(frames), 12u);
}

// Dragging over the scene orbits the camera: a parameter change, drawn at once.
TEST(Window, RedrawsWhenTheMouseOrbitsTheCamera) {
  const auto frames = windowFrames("orbit", 9, "xdotool mousemove 300 300 mousedown 1 mousemove 360 320 mouseup 1", 4);
  ASSERT_FALSE(frames.empty());
  EXPECT_GT(framesAfterSleeping(frames), 0u) << "no frame after the drag";
}
