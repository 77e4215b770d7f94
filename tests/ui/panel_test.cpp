// The ImGui panel driven headless with a simulated mouse, and the real window under Xvfb.
#include <gtest/gtest.h>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/gl/tier.h"
#include "common/i18n/text.h"
#include "common/ui/font.h"
#include "common/ui/panel.h"
#include "common/ui/panel_image.h"
#include "tests/support.h"
#include "tests/tiers.h"
#include "tests/xwd.h"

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
    ImGui_ImplOpenGL3_Init(gl::capabilities().es ? "#version 300 es" : "#version 410 core");  // as the window does
  }
  ~HeadlessImGui() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
  }
  std::string inputError;  // what the window would pass: why the last frame could not be drawn
  // One UI frame's draw lists with the mouse at `pos`, button down or up (ImGui::GetDrawData() until the
  // next frame).
  ImDrawData* lists(Panel& panel, std::vector<StepInfo>& infos, int& current, ParamSet& p, ImVec2 pos, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60;
    io.MousePos = pos;
    io.MouseDown[0] = down;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    panel.draw(infos, current, p, FrameStats{}, PanelStatus{}, {}, inputError);
    ImGui::Render();
    return ImGui::GetDrawData();
  }
  // ... drawn into `fb`.
  void frame(Panel& panel, std::vector<StepInfo>& infos, int& current, ParamSet& p, ImVec2 pos, bool down,
             gl::Framebuffer& fb) {
    ImDrawData* d = lists(panel, infos, current, p, pos, down);
    fb.bind();
    ImGui_ImplOpenGL3_RenderDrawData(d);
  }
};

// The message of the entry the panel refused for `param`, or "".
std::string entryError(const Panel& panel, const std::string& param) {
  const auto errors = panel.entryErrors();
  const auto it = errors.find(param);
  return it == errors.end() ? "" : it->second;
}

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

  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, uiFb);  // lays out (the table sizes its columns)
  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, uiFb);  // and records the settled rects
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

namespace {

// A click at the centre of the panel's rectangle `name` (hover, press, release: three frames).
void click(HeadlessImGui& ui, Panel& panel, std::vector<StepInfo>& infos, int& current, ParamSet& p,
           gl::Framebuffer& fb, const std::string& name) {
  ui.frame(panel, infos, current, p, ImVec2(0, 0), false, fb);
  ASSERT_TRUE(panel.widgetRects().count(name)) << name;
  const Panel::Rect r = panel.widgetRects().at(name);
  const ImVec2 at((r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2);
  ui.frame(panel, infos, current, p, at, false, fb);
  ui.frame(panel, infos, current, p, at, true, fb);
  ui.frame(panel, infos, current, p, at, false, fb);
}

}  // namespace

// The switcher: drawing changes nothing by itself; choosing 10.2 in its list makes 10.2 the current step, and
// it stays chosen; "reset to defaults" puts every parameter back.
TEST(Panel, StepSwitcherKeepsTheChosenStepAndParametersAreReset) {
  HeadlessImGui ui;
  PreparedStep s = prepare("10.1", {"a=1.5", "b=37"});
  std::vector<StepInfo> infos = {s.step->info(), makeStep("10.2")->info()};
  int current = 0;
  Panel panel;
  gl::Framebuffer fb(1280, 720);
  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, fb);
  EXPECT_EQ(current, 0);
  EXPECT_DOUBLE_EQ(s.params.f("a"), 1.5);  // drawing the panel changes nothing by itself

  click(ui, panel, infos, current, s.params, fb, "(step)");  // opens the list
  click(ui, panel, infos, current, s.params, fb, "(step) 10.2");
  EXPECT_EQ(current, 1);
  for (int k = 0; k < 3; ++k) ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, fb);
  EXPECT_EQ(current, 1) << "the chosen step must stay chosen";

  click(ui, panel, infos, current, s.params, fb, "(reset)");
  EXPECT_DOUBLE_EQ(s.params.f("a"), 0.25);
  EXPECT_DOUBLE_EQ(s.params.f("b"), 100.0);
}

namespace {

// Keys as ImGui 1.86 reads them: through io.KeyMap into io.KeysDown (the GLFW backend's job in the window).
enum TestKey { kEnter = 1, kBackspace, kA };

// Clicks into the text field of parameter `name`, selects all, then types `text` (nothing: the field is
// cleared) and presses Enter.
void typeInto(HeadlessImGui& ui, Panel& panel, std::vector<StepInfo>& infos, int& current, ParamSet& p,
              gl::Framebuffer& fb, const std::string& name, const std::string& text) {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Enter] = kEnter, io.KeyMap[ImGuiKey_Backspace] = kBackspace, io.KeyMap[ImGuiKey_A] = kA;
  ui.frame(panel, infos, current, p, ImVec2(0, 0), false, fb);
  ASSERT_TRUE(panel.widgetRects().count(name)) << name;
  const Panel::Rect r = panel.widgetRects().at(name);
  const ImVec2 at((r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2);
  ui.frame(panel, infos, current, p, at, false, fb);
  ui.frame(panel, infos, current, p, at, true, fb);   // click: the field takes the keyboard
  ui.frame(panel, infos, current, p, at, false, fb);
  auto press = [&](int key, bool ctrl) {
    io.KeyCtrl = ctrl, io.KeysDown[key] = true;
    ui.frame(panel, infos, current, p, at, false, fb);
    io.KeyCtrl = false, io.KeysDown[key] = false;
    ui.frame(panel, infos, current, p, at, false, fb);
  };
  press(kA, true);        // select all
  press(kBackspace, false);  // and delete it
  io.AddInputCharactersUTF8(text.c_str());
  ui.frame(panel, infos, current, p, at, false, fb);
  press(kEnter, false);
}

}  // namespace

// An image or mesh field cleared in the panel means "none" where the parameter allows it; a name that is
// neither an asset nor a file is refused (the last good value stays) and shown at the top, as is an error
// of the frame itself, under "input error", above the parameters.
TEST(Panel, EmptyFieldMeansNoneAndInputErrorsShowAtTheTop) {
  HeadlessImGui ui;
  const std::string obj = std::string(CGLAB_TEST_TMP) + "/panel_quad.obj";
  std::ofstream(obj) << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n";
  PreparedStep s = prepare("10.2", {"mesh=" + obj});
  std::vector<StepInfo> infos = {s.step->info()};
  int current = 0;
  Panel panel;
  gl::Framebuffer fb(1280, 720);

  typeInto(ui, panel, infos, current, s.params, fb, "mesh", "");
  EXPECT_EQ(s.params.str("mesh"), "") << "an emptied mesh field means: no mesh, the `object` instead";
  EXPECT_TRUE(panel.entryErrors().empty());

  typeInto(ui, panel, infos, current, s.params, fb, "normal_map", "");  // a normal map is not optional
  EXPECT_EQ(s.params.str("normal_map"), "stone_normal");
  EXPECT_NE(entryError(panel, "normal_map").find("parameter 'normal_map': empty"), std::string::npos) << entryError(panel, "normal_map");

  typeInto(ui, panel, infos, current, s.params, fb, "normal_map", "no_such_file.png");
  EXPECT_EQ(s.params.str("normal_map"), "stone_normal");
  EXPECT_NE(entryError(panel, "normal_map").find("no asset or file 'no_such_file.png'"), std::string::npos) << entryError(panel, "normal_map");

  // the error section sits above the parameters: with it shown they move down, without it they move back
  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, fb);
  const float withError = panel.widgetRects().at("normal_map").min.y;
  typeInto(ui, panel, infos, current, s.params, fb, "normal_map", "stone_normal");
  EXPECT_TRUE(panel.entryErrors().empty());
  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, fb);
  const float without = panel.widgetRects().at("normal_map").min.y;
  EXPECT_GT(withError, without + 10);
  ui.inputError = "parameter 'normal_map': image 'x.png' is corrupt";
  ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, fb);
  EXPECT_GT(panel.widgetRects().at("normal_map").min.y, without + 10);
}

// The panel's font has a glyph for every character of every text the program may show (the catalogues in
// both languages, the titles, docs, units and ranges of every step), so none shows as '?'.
TEST(Panel, TheFontHasEveryGlyphOfEveryText) {
  HeadlessImGui ui;
  UiFont font;
  ASSERT_EQ(font.load(panelTexts()), "") << "the CJK font asset is missing: run ./cglab once (assets/fetch)";
  const ImFont* f = ImGui::GetIO().Fonts->Fonts[0];
  size_t glyphs = 0;
  std::string lacking;
  for (const auto& text : panelTexts())
    for (ImWchar c : codepoints(text)) {
      ++glyphs;
      if (!f->FindGlyphNoFallback(c)) lacking += "U+" + std::to_string(unsigned(c)) + " in \"" + text + "\"\n";
    }
  EXPECT_TRUE(lacking.empty()) << lacking;
  EXPECT_GT(glyphs, 10000u);
}

namespace {

// The content scales of the screens the panel is checked on: 96 dpi, Windows' 150 %, a Retina display.
constexpr float kScales[] = {1, 1.5f, 2};

// Each step's panel in `lang`, with an input error shown, the font loaded as the window loads it: at 1280x720,
// or at `scale` (a dense screen's content scale, Panel::setScale) the window's size there, 1280x720 times it.
struct StepPanels {
  HeadlessImGui ui;
  UiFont font;
  float scale;
  gl::Framebuffer fb;
  explicit StepPanels(float scale = 1) : scale(scale), fb(int(1280 * scale), int(720 * scale)) {
    EXPECT_EQ(font.load(panelTexts()), "");
    font.setScale(scale);
    ImGui::GetIO().DisplaySize = ImVec2(float(fb.width()), float(fb.height()));
  }
  template <class F>
  void forEachStep(Lang lang, F check) {
    setLanguage(lang);
    for (const auto& make : steps()) {
      PreparedStep s = prepare(make()->info().id, {});
      std::vector<StepInfo> infos = {s.step->info()};
      int current = 0;
      Panel panel;
      panel.setScale(scale);
      ui.inputError = trf("parameter '%s': empty; give %s", "normal_map", "an asset name or a file path");
      for (int k = 0; k < 3; ++k) ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, fb);
      check(s, panel);
    }
    setLanguage(Lang::En);
  }
};

}  // namespace

// In Chinese every label, choice, heading and note of every step's panel comes from a catalogue, and the
// font has all their glyphs.
TEST(Panel, EveryStepsPanelInChineseIsTranslatedWithEveryGlyph) {
  StepPanels panels;
  panels.forEachStep(Lang::Zh, [](PreparedStep& s, Panel& panel) {
    const auto missing = panel.takeMissingGlyphs();
    EXPECT_TRUE(missing.empty()) << s.step->info().id << ": " << missing.size() << " characters drawn as '?'";
  });
  std::string untranslatedTexts;
  for (const auto& t : untranslated()) untranslatedTexts += "  \"" + t + "\"\n";
  EXPECT_TRUE(untranslatedTexts.empty()) << "shown in English under zh:\n" << untranslatedTexts;
}

namespace {

// The lists drawn straight into `fb` over its scene colour, as the window drew them before PanelImage.
void drawDirectly(ImDrawData* d, gl::Framebuffer& fb, int left) {
  const float scene[] = {0.2f, 0.4f, 0.6f, 1}, black[] = {0, 0, 0, 1};
  fb.bind();
  glClearBufferfv(GL_COLOR, 0, scene);
  glEnable(GL_SCISSOR_TEST);
  glScissor(left, 0, fb.width() - left, fb.height());
  glClearBufferfv(GL_COLOR, 0, black);
  glDisable(GL_SCISSOR_TEST);
  ImGui_ImplOpenGL3_RenderDrawData(d);
}

// The panel by way of the texture is the panel drawn directly: the same but for llvmpipe's rounding of an
// antialiased edge drawn at another origin (the texture's columns start at 0, the window's at `left`): at most
// one level in a channel, in at most 1 of 10000 channel values (seen: 3 values of 2.8 million on one machine,
// none on another).
void expectSamePicture(const std::vector<unsigned char>& got, const std::vector<unsigned char>& want, const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  size_t differ = 0;
  int worst = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const int d = std::abs(int(got[i]) - int(want[i]));
    differ += d > 0, worst = std::max(worst, d);
  }
  EXPECT_LE(worst, 1) << what << " is not the panel: a channel differs by " << worst << " levels";
  EXPECT_LE(differ, got.size() / 10000) << what << " is not the panel: " << differ << " channel values differ";
}

// `fb` with its scene colour, then the panel by way of `image`; whether the lists were drawn.
bool drawByImage(PanelImage& image, ImDrawData* d, gl::Framebuffer& fb, int left) {
  const float scene[] = {0.2f, 0.4f, 0.6f, 1};
  fb.bind();
  glClearBufferfv(GL_COLOR, 0, scene);
  return image.draw(d, fb.id(), left, fb.width() - left, fb.height());
}

}  // namespace

// The kept panel is the panel: in the frame that draws it into the texture, in the frames that only copy it
// (into a back buffer that lost it), and after a change, which draws it again; by either copy. An open tooltip
// over the picture goes straight to the window, over the scene.
TEST(PanelImage, CopiesThePanelAsDrawnAndDrawsAgainOnlyWhenItChanges) {
  for (PanelCopy copy : {PanelCopy::Blit, PanelCopy::Triangle}) {  // each copy, the window's and the browser's
    SCOPED_TRACE(copy == PanelCopy::Blit ? "blit" : "triangle");
    HeadlessImGui ui;
    PreparedStep s = prepare("10.1", {});
    std::vector<StepInfo> infos = {s.step->info()};
    int current = 0;
    Panel panel;
    const int left = 1280 - int(Panel::kWidth);
    gl::Framebuffer direct(1280, 720), kept(1280, 720);
    PanelImage image(copy);
    const ImVec2 away(10, 10);  // over the picture: hovers nothing
    for (int settle = 0; settle < 3; ++settle) ui.lists(panel, infos, current, s.params, away, false);

    drawDirectly(ui.lists(panel, infos, current, s.params, away, false), direct, 0);
    ImDrawData* d = ui.lists(panel, infos, current, s.params, away, false);
    drawDirectly(d, direct, left);
    EXPECT_TRUE(drawByImage(image, d, kept, left)) << "the first frame draws the panel";
    const auto shown = direct.readColor();
    expectSamePicture(kept.readColor(), shown, "the panel drawn into the texture");
    for (int frame = 0; frame < 2; ++frame) {
      EXPECT_FALSE(drawByImage(image, ui.lists(panel, infos, current, s.params, away, false), kept, left))
          << "unchanged lists are drawn again";
      expectSamePicture(kept.readColor(), shown, "the copied panel");
    }

    s.params.setValue("a", {1.25, 0, 0});  // the slider shows another value
    d = ui.lists(panel, infos, current, s.params, away, false);
    drawDirectly(d, direct, left);
    EXPECT_TRUE(drawByImage(image, d, kept, left)) << "a changed value is not drawn";
    EXPECT_NE(direct.readColor(), shown);
    expectSamePicture(kept.readColor(), direct.readColor(), "the panel drawn again after a change");

    ASSERT_TRUE(panel.widgetRects().count("a"));
    const Panel::Rect r = panel.widgetRects().at("a");  // a's row: its tooltip, pushed left of the screen's edge
    const ImVec2 onA(r.min.x + 4, (r.min.y + r.max.y) / 2);
    for (int settle = 0; settle < 3; ++settle) ui.lists(panel, infos, current, s.params, onA, false);
    d = ui.lists(panel, infos, current, s.params, onA, false);
    drawDirectly(d, direct, left);
    EXPECT_TRUE(drawByImage(image, d, kept, left));
    const auto withTip = kept.readColor();
    expectSamePicture(withTip, direct.readColor(), "the panel with a tooltip over the picture");
    size_t overPicture = 0;  // pixels left of the panel that are not the scene colour any more
    for (size_t k = 0; k < withTip.size(); k += 3)
      overPicture += int(k / 3 % 1280) < left && withTip[k + 2] != 153;
    EXPECT_GT(overPicture, 100u) << "the tooltip does not reach over the picture: the test shows nothing";
  }
}

// No label is cut, in either language: a parameter's display name and the lecture's name beside it (or under
// it, where the name column cannot hold both: 10.6's "地形高度贴图 terrain_heightmap") end before the column
// of its widget begins, at every scale the panel is checked on; and in Chinese the step's title begins with
// its Chinese name.
TEST(Panel, EveryLabelFitsItsColumnInBothLanguages) {
  for (float scale : kScales) {
    StepPanels panels(scale);
    for (Lang lang : {Lang::En, Lang::Zh})
      panels.forEachStep(lang, [&](PreparedStep& s, Panel& panel) {
        const auto &rects = panel.widgetRects(), &labels = panel.labelRects();
        const std::string where = s.step->info().id + std::string(" ") + languageCode(lang) + " at scale " + std::to_string(scale);
        size_t own = 0;
        for (const auto& d : s.params.decls()) {
          if (!d.group.empty()) continue;  // folded: not drawn
          ++own;
          ASSERT_TRUE(labels.count(d.name) && rects.count(d.name)) << where << " " << d.name;
          EXPECT_LT(labels.at(d.name).max.x, rects.at(d.name).min.x) << where << " " << d.name << " is cut";
        }
        EXPECT_GT(own, 3u) << where;
        const std::string& title = s.step->info().title;
        const std::string first = shownTitle(title).substr(0, shownTitle(title).find(" ("));
        EXPECT_EQ(first, lang == Lang::Zh ? title.substr(title.rfind(" (") + 2, title.size() - title.rfind(" (") - 3)
                                          : title.substr(0, title.rfind(" (")))
            << where;
        EXPECT_EQ(displayWidth(first) < first.size(), lang == Lang::Zh) << where << ": " << first;  // wide: 3 bytes, 2 columns
      });
  }
}

// At 1280x720, in both languages, the frame rate, an input error and every parameter of the step's own (the
// shared light and camera ones are folded) are on the screen without scrolling; on a dense screen too, in the
// window's size there.
TEST(Panel, FitsAt1280x720InBothLanguagesAndOnDenseScreens) {
  for (float scale : kScales) {
    StepPanels panels(scale);
    const float bottom = 720 * scale;
    for (Lang lang : {Lang::En, Lang::Zh})
      panels.forEachStep(lang, [&](PreparedStep& s, Panel& panel) {
        const auto& rects = panel.widgetRects();
        const std::string where = s.step->info().id + std::string(" ") + languageCode(lang) + " at scale " + std::to_string(scale);
        for (const char* r : {"(cost)", "(errors)", "(step)", "(language)"}) {
          ASSERT_TRUE(rects.count(r)) << where << " " << r;
          EXPECT_LE(rects.at(r).max.y, bottom) << where << " " << r;
        }
        EXPECT_GT(rects.at("(errors)").max.y - rects.at("(errors)").min.y, 20 * scale) << where << ": no error shown";
        size_t own = 0;
        for (const auto& d : s.params.decls()) {
          if (!d.group.empty()) continue;
          ++own;
          ASSERT_TRUE(rects.count(d.name)) << where << " " << d.name;
          EXPECT_LE(rects.at(d.name).max.y, bottom) << where << " " << d.name << " is below the window";
        }
        EXPECT_GE(own, 4u) << where;
      });
  }
}

// A path in Chinese (typed, pasted, or in an error) joins the font atlas: one frame shows '?', the next the
// characters.
TEST(Panel, ChinesePathsDisplayAfterOneFrame) {
  StepPanels panels;
  PreparedStep s = prepare("10.2", {});
  std::vector<StepInfo> infos = {s.step->info()};
  int current = 0;
  Panel panel;
  const std::string path = "/home/鑫/桌面/甓.png";  // 甓 (a brick) is in no catalogue
  typeInto(panels.ui, panel, infos, current, s.params, panels.fb, "normal_map", path);
  EXPECT_NE(entryError(panel, "normal_map").find(path), std::string::npos) << entryError(panel, "normal_map");
  const auto missing = panel.takeMissingGlyphs();
  EXPECT_TRUE(missing.count(0x7513)) << "甓 was in the atlas before";
  ASSERT_TRUE(panels.font.add(missing));
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  panels.ui.frame(panel, infos, current, s.params, ImVec2(0, 0), false, panels.fb);
  EXPECT_TRUE(panel.takeMissingGlyphs().empty());
  EXPECT_FALSE(panels.font.add(codepoints(path))) << "nothing new: no rebuild";
}

namespace {

// A 1280x720 picture of 10.1's window: the panel is the right Panel::kWidth pixels, its title bar ImGui's
// dark style's blue (0.16, 0.29, 0.48), its body the window background (0.06) with text on it; the scene
// left of it has the gold torus.
void expectPanelBesideTorus(const Image& img, const std::string& what) {
  ASSERT_EQ(img.width, 1280) << what;
  ASSERT_EQ(img.height, 720) << what;
  auto px = [&](int x, int y, int c) { return img.pixels[(size_t(y) * img.width + x) * img.channels + c]; };
  const int x0 = 1280 - int(Panel::kWidth);
  int title = 0, text = 0, gold = 0;
  for (int x = x0 + 2; x < 1278; ++x) title += std::abs(px(x, 8, 2) - 0.48f) < 0.03f && std::abs(px(x, 8, 0) - 0.16f) < 0.03f;
  for (int y = 30; y < 400; ++y)
    for (int x = x0 + 2; x < 1278; ++x) text += px(x, y, 0) > 0.8f && px(x, y, 1) > 0.8f && px(x, y, 2) > 0.8f;
  for (int y = 0; y < 720; y += 4)
    for (int x = 0; x < x0; x += 4) gold += px(x, y, 0) > px(x, y, 2) + 0.1f;
  EXPECT_GT(title, int(Panel::kWidth) / 2) << what << ": no title bar of the panel";
  EXPECT_GT(text, 500) << what << ": no text in the panel";
  EXPECT_GT(gold, 1000) << what << ": no torus";
}

}  // namespace

// The real window: GLFW on GLX under Xvfb, 30 frames, a screenshot with the panel in it.
TEST(Window, SmokeTestUnderXvfbShowsThePanel) {
  const std::string shot = std::string(CGLAB_TEST_TMP) + "/window.png";
  std::filesystem::remove(shot);
  const std::string cmd = xvfbRun() + " " CGLAB_BINARY " run 10.1 --frames 30 --screenshot " +
                          shot + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Image img = readImage(shot);
  expectPanelBesideTorus(img, shot);
  auto px = [&](int x, int y, int c) { return img.pixels[(size_t(y) * img.width + x) * img.channels + c]; };
  const int x0 = 1280 - int(Panel::kWidth);

  // Same render path both ways: the window's scene equals a headless render of that size. The window draws
  // into its back buffer (BGRX8 under Xvfb), headless into an RGBA8 renderbuffer, and llvmpipe's conversion
  // to the two formats rounds a few values apart: 48 of 1.9 million channel values, by one level.
  const std::string file = std::string(CGLAB_TEST_TMP) + "/window_scene";
  const std::string render = CGLAB_BINARY " render 10.1 --size " + std::to_string(x0) + "x720 -o " + file + " > /dev/null";
  ASSERT_EQ(std::system(render.c_str()), 0);
  const Image headless = readImage(file + ".png");
  ASSERT_EQ(headless.width, x0);
  ASSERT_EQ(headless.height, 720);
  size_t differ = 0;
  float worst = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < x0; ++x)
      for (int c = 0; c < 3; ++c) {
        const float d = std::abs(px(x, y, c) - headless.pixels[(size_t(y) * headless.width + x) * 3 + c]);
        differ += d > 0, worst = std::max(worst, d);
      }
  EXPECT_LE(worst, 1.0f / 255 + 1e-6f) << "window and headless disagree by more than rounding";
  EXPECT_LT(differ, size_t(x0) * 720 * 3 / 1000) << "window and headless disagree in more than 0.1 % of the values";
}

// A frame whose panel is on the screen already presents the scene alone (GLX_MESA_copy_sub_buffer), and the
// screen still shows both: the X screen, taken while the window draws, has the panel's title bar and text
// beside the gold torus, and most of the frames logged were presented in part.
TEST(Window, PresentsTheSceneAloneWhileThePanelStaysOnTheScreen) {
  const std::string shot = std::string(CGLAB_TEST_TMP) + "/screen.xwd", log = std::string(CGLAB_TEST_TMP) + "/present.json";
  std::filesystem::remove(shot), std::filesystem::remove(log);
  const std::string script = "CGLAB_STATE=off " CGLAB_BINARY " run 10.1 --frames 400 --frame-log " + log + " > /dev/null & "
                             "xdotool search --sync --onlyvisible --name \"CG Lab\" > /dev/null; sleep 1; "
                             "xwd -root -silent > " + shot + "; wait $!";
  const std::string cmd = xvfbRun() + " sh -c '" + script + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (xwd: Debian's x11-apps)";
  size_t scene = 0, frames = 0;
  for (const auto& f : nlohmann::json::parse(std::ifstream(log))) ++frames, scene += f["presented"] == "scene";
  ASSERT_GT(frames, 100u);
  EXPECT_GT(scene, frames / 2) << "presented in part in " << scene << " of " << frames
                               << " frames: this GLX lacks GLX_MESA_copy_sub_buffer, or the panel changed in most";
  expectPanelBesideTorus(readXwd(shot), "the X screen");
}

namespace {

struct LoggedFrame {
  double at;
  bool continuous;
  glm::dvec3 camera;     // yaw, pitch, distance
  std::string measured;  // how the measurement that reached the panel in this frame counted; "" for none
};

// `cglab run 10.1 --seconds S` under Xvfb, with `during` run beside it (a shell command, on the same display,
// started `afterS` seconds after the window appeared); the frames the window drew, from its --frame-log.
std::vector<LoggedFrame> windowFrames(const std::string& name, double seconds, const std::string& during = "",
                                      double afterS = 0, const std::string& env = "") {
  const std::string log = std::string(CGLAB_TEST_TMP) + "/" + name + ".json";
  std::filesystem::remove(log);
  std::string script = "CGLAB_STATE=off " + env + " " CGLAB_BINARY " run 10.1 --seconds " + std::to_string(seconds) + " --frame-log " + log +
                       " > /dev/null & ";
  if (!during.empty())
    script += "xdotool search --sync --name \"CG Lab\" > /dev/null; sleep " + std::to_string(afterS) + "; " + during + "; ";
  script += "wait $!";
  std::string quoted;  // the script as one single-quoted word: each ' in it (an env value's) closed, escaped, reopened
  for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string cmd = xvfbRun() + " sh -c '" + quoted + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::vector<LoggedFrame> frames;
  if (!std::filesystem::exists(log)) {
    ADD_FAILURE() << "the window wrote no frame log: " << cmd;
    return frames;
  }
  for (const auto& f : nlohmann::json::parse(std::ifstream(log)))
    frames.push_back({f["t"], f["ms"].is_number(), {f["camera"][0], f["camera"][1], f["camera"][2]},
                      f["measured"].is_string() ? f["measured"].get<std::string>() : ""});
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

// The panel's measured notes on every GL tier (tests/tiers.h): the window measures its first frame with the
// storage buffers' atomics on GL 4.5 and per visible pixel on GL 4.1 and OpenGL ES 3.0, and the measurement
// reaches the panel.
TEST(Window, MeasuresOnEveryGlTier) {
  for (const auto& [tier, env] : tierEnvironment()) {
    SCOPED_TRACE(tier);
    const auto frames = windowFrames("measured_" + tier, 5, "", 0, env + " CGLAB_GL=" + tier);
    ASSERT_FALSE(frames.empty()) << "the window drew nothing";
    size_t measured = 0;
    for (const auto& f : frames) {
      if (f.measured.empty()) continue;
      ++measured;
      EXPECT_EQ(f.measured, tier == "4.5" ? "atomics" : "per visible pixel");
    }
    EXPECT_GE(measured, 1u) << "no measurement reached the panel";
  }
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

// Dragging over the scene orbits the camera: a parameter change, drawn at once. The frames after the drag
// were drawn with another yaw and pitch than the first; the same path of the pointer with no button pressed
// orbits nothing (a hover wakes the window for a few frames, with the camera where it was).
TEST(Window, RedrawsWhenTheMouseOrbitsTheCamera) {
  const auto frames = windowFrames("orbit", 9, "xdotool mousemove 300 300 mousedown 1 mousemove 360 320 mouseup 1", 4);
  ASSERT_FALSE(frames.empty());
  EXPECT_GT(framesAfterSleeping(frames), 0u) << "no frame after the drag";
  const glm::dvec3 first = frames.front().camera, last = frames.back().camera;
  EXPECT_GT(std::abs(last.x - first.x), 1.0) << "the drag of 60 px across did not turn the yaw";
  EXPECT_GT(std::abs(last.y - first.y), 0.1) << "the drag of 20 px down did not turn the pitch";
  EXPECT_EQ(last.z, first.z) << "a drag does not zoom";
  const auto hovered = windowFrames("hover", 9, "xdotool mousemove 300 300 mousemove 360 320", 4);
  ASSERT_FALSE(hovered.empty());
  for (const auto& f : hovered) EXPECT_EQ(f.camera, hovered.front().camera) << "the camera moved without a drag";
}

// A stray Esc does not lose the window: with the help line open (`?`), Esc closes it and the window runs on;
// the next Esc, with nothing open, quits.
TEST(Window, EscapeClosesTheHelpBeforeItQuits) {
  const std::string script = "CGLAB_STATE=off " CGLAB_BINARY " run 10.1 --seconds 60 > /dev/null & pid=$!; "
                             "xdotool search --sync --onlyvisible --name \"CG Lab\" windowfocus %1 sleep 1 key question sleep 1 "
                             "key Escape sleep 2; kill -0 $pid || exit 3; xdotool key Escape; wait $pid";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cmd = xvfbRun() + " sh -c '" + script + "'";
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(WEXITSTATUS(rc), 3) << "Esc with the help open quit the window";
  EXPECT_EQ(rc, 0) << cmd;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30)
      << "Esc with nothing open did not quit";
}

// Esc quits the window, as does Ctrl+Q: the process ends long before its --seconds. (The focus goes to the
// window once it is mapped: focusing it before, as a slow sanitized start allows, is an X error.)
TEST(Window, EscapeOrCtrlQQuits) {
  for (const char* key : {"Escape", "ctrl+q"}) {
    const std::string script = "CGLAB_STATE=off " CGLAB_BINARY " run 10.1 --seconds 60 > /dev/null & "
                               "xdotool search --sync --onlyvisible --name \"CG Lab\" windowfocus %1 sleep 1 key " + std::string(key) +
                               "; wait $!";
    const auto t0 = std::chrono::steady_clock::now();
    const std::string cmd = xvfbRun() + " sh -c '" + script + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30) << key << " did not quit";
  }
}
