// The window: GLFW (the best GL tier, common/gl/tier.h), the scene drawn into the back buffer left of the ImGui panel,
// the mouse orbiting the camera, and the step switcher keeping each step's values while you switch.
// A frame pays only for what it shows: no debug context unless asked (--debug), an RGBA8 scene, one frame
// measured every Panel::kSampleS while the panel's "measured" section is open, and no frame at all while
// nothing changes.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "common/lesson/window.h"

#include "common/lesson/last_good.h"
#include "common/lesson/window_state.h"
#include "common/lesson/present.h"
#include "common/assets/assets.h"
#include "common/gl/context.h"
#include "common/gl/gl.h"
#include "common/gl/glfw_context.h"
#include "common/gl/tier.h"
#include "common/i18n/text.h"
#include "common/os/atomic_file.h"
#include "common/ui/font.h"
#include "common/ui/panel.h"
#include "common/ui/panel_image.h"

namespace cglab {

namespace {

// The window's frame clock: the rate of the frames drawn one after the other in the last half second, and
// when to draw at all. It draws while something moves (input in the last few frames, the `time` parameter
// playing, a measurement due or on its way, --frames) and otherwise sleeps in glfwWaitEventsTimeout, waking
// every kFileCheckS to look for edited shaders; minimised or zero-sized, it sleeps until an event.
class FrameClock {
 public:
  static constexpr double kFileCheckS = 0.25;
  static constexpr int kSettleFrames = 3;  // ImGui needs a few frames after an input to show its result
  void input() { settle_ = kSettleFrames; }
  bool settling() const { return settle_ > 0; }
  void drawn(double now, double cpuMs, bool continuous) {
    if (settle_ > 0) --settle_;
    if (!continuous) times_.clear();  // after a sleep the interval says nothing about the frame's cost
    times_.push_back({now, cpuMs});
    while (times_.size() > 2 && now - times_.front().at > Panel::kSampleS) times_.erase(times_.begin());
  }
  void idle() { times_.clear(), shown_ = {}; }
  // The window stopped drawing half a second ago with a rate on the panel: one more frame shows the idle line
  // instead (the last rate would otherwise stay on the screen as if it were still drawing).
  bool idleDue(double now) const { return settle_ == 0 && times_.size() >= 2 && now - times_.back().at >= Panel::kSampleS; }
  // The rate over the last half second, renewed once every half second: a figure that changed in every
  // frame would make the panel's pixels change in every frame (PanelImage draws it again only then).
  PanelStatus status() {
    if (times_.size() < 2) return shown_ = {};
    const double span = times_.back().at - times_.front().at;
    if (shown_.fps > 0 && times_.back().at - shownAt_ < Panel::kSampleS) return shown_;
    double cpu = 0;
    for (size_t k = 1; k < times_.size(); ++k) cpu += times_[k].cpuMs;
    shown_.fps = double(times_.size() - 1) / span, shown_.frameMs = 1000 * span / double(times_.size() - 1);
    shown_.cpuMs = cpu / double(times_.size() - 1);
    shownAt_ = times_.back().at;
    return shown_;
  }

 private:
  struct Tick {
    double at, cpuMs;
  };
  std::vector<Tick> times_;
  PanelStatus shown_;
  double shownAt_ = 0;
  int settle_ = kSettleFrames;
};

// An input event for ImGui, queued until a frame takes it: ImGui 1.86 reads a key's state once a frame, so a
// press and release that both came between two frames (Enter 20 ms after the last character typed) were lost.
struct UiEvent {
  enum Kind { Key, Char, Button, Scroll, CursorEnter, Focus } kind;
  int a = 0, b = 0, c = 0, d = 0;  // Key: key, scancode, action, mods; Char: codepoint; Button: button, action,
                                   // mods; CursorEnter, Focus: entered, focused
  double x = 0, y = 0;             // Scroll
};

struct Session {  // every step of the chapter, each with its own parameter values
  std::vector<std::unique_ptr<Step>> steps;
  std::vector<ParamSet> params;
  std::vector<StepInfo> infos;
  std::vector<LastGood> lastGood;  // each step's values drawn where a typed one cannot be
  double scroll = 0, lastSwap = 0;
  bool toggleHelp = false;
  bool escape = false;   // Esc pressed with no edit or popup open: closes the help, else quits
  bool exposed = false;  // the window system asked for a redraw: the front buffer may have lost the panel
  // A drag of the left button that began where the panel does not want the mouse: the cursor's motion since
  // the last frame, summed from the events, so that a drag shorter than a frame still orbits (polled once a
  // frame, a press, move and release between two frames were lost).
  bool dragging = false;
  double cursorX = 0, cursorY = 0, dragX = 0, dragY = 0;
  FrameClock clock;
  std::vector<UiEvent> events;  // for ImGui, in order (feedImGui)
  bool canQuit = true;   // Esc and Ctrl+Q close the window (a browser's page has nowhere to go back to)
  std::string dropped;   // a file dropped on the window, for the next frame's step
};

// Hands ImGui the queued events of one frame: up to the second change of one key or mouse button, a release
// after a press (Ctrl+A comes as Ctrl down, A down, Ctrl up, A up: the frame must see both down), or a
// character after a press (ImGui reads a frame's characters before its keys). Each change reaches ImGui in the
// order it came. Returns whether events are left for the next frame.
bool feedImGui(Session& s, GLFWwindow* w) {
  std::vector<int> changed;  // keys, and buttons as -1 - button, changed in this frame
  bool pressed = false;
  size_t k = 0;
  for (; k < s.events.size(); ++k) {
    const UiEvent& e = s.events[k];
    const int action = e.kind == UiEvent::Key ? e.c : e.kind == UiEvent::Button ? e.b : GLFW_REPEAT;
    if (action != GLFW_REPEAT) {
      const int id = e.kind == UiEvent::Key ? e.a : -1 - e.a;
      if (std::find(changed.begin(), changed.end(), id) != changed.end() || (action == GLFW_RELEASE && pressed)) break;
      changed.push_back(id);
    }
    if (e.kind == UiEvent::Char && pressed) break;
    pressed |= action == GLFW_PRESS;
    switch (e.kind) {
      case UiEvent::Key: ImGui_ImplGlfw_KeyCallback(w, e.a, e.b, e.c, e.d); break;
      case UiEvent::Char: ImGui_ImplGlfw_CharCallback(w, unsigned(e.a)); break;
      case UiEvent::Button: ImGui_ImplGlfw_MouseButtonCallback(w, e.a, e.b, e.c); break;
      case UiEvent::Scroll: ImGui_ImplGlfw_ScrollCallback(w, e.x, e.y); break;
      case UiEvent::CursorEnter: ImGui_ImplGlfw_CursorEnterCallback(w, e.a); break;
      case UiEvent::Focus: ImGui_ImplGlfw_WindowFocusCallback(w, e.a); break;
    }
  }
  s.events.erase(s.events.begin(), s.events.begin() + std::ptrdiff_t(k));
  return !s.events.empty();
}

// The smallest window that shows a picture beside the panel at `scale` (Panel::setScale), in units of
// `perUnit` framebuffer pixels (pixelsPerUnit: the window system's units); a smaller one says so instead.
struct MinimumSize {
  int width, height;
};
MinimumSize minimumSize(float scale, double perUnit = 1) {
  return {int(std::ceil((Panel::kWidth + 160) * scale / perUnit)), int(std::ceil(360 * scale / perUnit))};
}

// Any input: the window draws the next few frames. Returns the window's session.
Session& onInput(GLFWwindow* w) {
  auto& s = *static_cast<Session*>(glfwGetWindowUserPointer(w));
  s.clock.input();
  return s;
}

// Keys the panel does not take while a text field is being edited: Ctrl+Q quits, ? or F1 toggles the help
// line, Esc closes what is open first (ImGui ends an edit or closes a popup on it itself; the help line is
// closed by the frame) and quits only when nothing is: a stray Esc does not lose the window.
void onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  Session& s = onInput(w);
  s.events.push_back({UiEvent::Key, key, scancode, action, mods});
  if (action != GLFW_PRESS || ImGui::GetCurrentContext() == nullptr || ImGui::GetIO().WantTextInput) return;
  if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL) && s.canQuit) glfwSetWindowShouldClose(w, 1);
  if (key == GLFW_KEY_ESCAPE && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) s.escape = true;
  if (key == GLFW_KEY_F1) s.toggleHelp = true;
}

void onChar(GLFWwindow* w, unsigned codepoint) {
  Session& s = onInput(w);
  s.events.push_back({UiEvent::Char, int(codepoint)});
  if (codepoint == '?' && ImGui::GetCurrentContext() && !ImGui::GetIO().WantTextInput) s.toggleHelp = true;
}

// A file dropped on the window (the browser's page: on its canvas, or through its file picker): the last one.
void onDrop(GLFWwindow* w, int count, const char** paths) {
  if (count > 0) onInput(w).dropped = paths[count - 1];
}

// The parameter a dropped file is for: a mesh file the step's mesh; an image the image parameter its name
// suggests (height, bump, dem: a height map; normal: a normal map; color, albedo, diffuse: a colour map), else
// the step's first normal map, else its first image. nullptr: the step reads no such file.
const ParamDecl* dropTarget(const ParamSet& p, const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  const std::string ext = name.find('.') == std::string::npos ? "" : name.substr(name.find_last_of('.'));
  const bool mesh = ext == ".obj" || ext == ".gltf" || ext == ".glb";
  auto has = [](const std::string& text, std::initializer_list<const char*> words) {
    for (const char* w : words)
      if (text.find(w) != std::string::npos) return true;
    return false;
  };
  const char* kind = has(name, {"height", "bump", "dem", "disp"}) ? "height"
                     : has(name, {"normal", "nrm"})                 ? "normal"
                     : has(name, {"color", "colour", "albedo", "diffuse"}) ? "color"
                                                                     : "normal";
  const ParamDecl* first = nullptr;
  for (const ParamDecl& d : p.decls()) {
    if (d.type != (mesh ? ParamType::Mesh : ParamType::Image)) continue;
    if (mesh || d.name.find(kind) != std::string::npos) return &d;
    if (!first) first = &d;
  }
  return first;
}

// ImGui's frame in framebuffer pixels: where a window unit is several pixels (a Retina display's point is
// 2), ImGui's GLFW backend gives the size and the mouse in window units and magnifies the drawing, which
// blurs the text; the panel is laid out in pixels instead, at its scale (Panel::setScale), the font
// rasterized at that size. Elsewhere a unit is a pixel and nothing changes.
// ImGui 1.86 aborts on a frame that took no time ("Need a positive DeltaTime!"), and a browser may give two
// frames the same clock (Chromium's virtual time, Firefox's 100 ms under resistFingerprinting): the frame
// after the same instant counts as a microsecond.
void newImGuiFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 perUnit = io.DisplayFramebufferScale;
  io.DisplaySize = ImVec2(io.DisplaySize.x * perUnit.x, io.DisplaySize.y * perUnit.y);
  if (io.MousePos.x != -FLT_MAX) io.MousePos = ImVec2(io.MousePos.x * perUnit.x, io.MousePos.y * perUnit.y);
  io.DisplayFramebufferScale = ImVec2(1, 1);
  if (io.DeltaTime <= 0) io.DeltaTime = 1e-6f;
  ImGui::NewFrame();
}

// Framebuffer pixels per window unit: 2 on a Retina display, else 1.
double pixelsPerUnit(GLFWwindow* w) {
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(w, &ww, &wh), glfwGetFramebufferSize(w, &fw, &fh);
  return ww > 0 && fw > 0 ? double(fw) / ww : 1.0;
}

// Too small a window for the picture: the reason, where the picture would be, and the size it needs in
// window units (`needed`: what the window system shows).
void drawTooSmall(int w, int h, MinimumSize needed) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  newImGuiFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImGui::GetIO().DisplaySize);
  ImGui::Begin("##too small", nullptr, ImGuiWindowFlags_NoDecoration);
  ImGui::TextWrapped("%s", trf("The window is too small for the picture and the panel: make it at least %dx%d.",
                               needed.width, needed.height).c_str());
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}


void onScroll(GLFWwindow* w, double dx, double dy) {
  Session& s = onInput(w);
  s.events.push_back({UiEvent::Scroll, 0, 0, 0, 0, dx, dy});
  s.scroll += dy;
}

void onCursor(GLFWwindow* w, double x, double y) {
  Session& s = onInput(w);
  if (s.dragging) s.dragX += x - s.cursorX, s.dragY += y - s.cursorY;
  s.cursorX = x, s.cursorY = y;
}

void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  Session& s = onInput(w);
  s.events.push_back({UiEvent::Button, button, action, mods});
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    s.dragging = action == GLFW_PRESS && ImGui::GetCurrentContext() && !ImGui::GetIO().WantCaptureMouse;
}

void screenshot(const std::string& path, int w, int h) {
  const gl::Framebuffer whole(gl::Framebuffer::WindowColumns{}, w, h);  // all of the back buffer's columns
  writePng(path, w, h, 3, whole.readColor(), {{"Software", std::string("CG Lab ") + CGLAB_VERSION}});
}

// Every frame drawn: when (s since the window opened), for a frame drawn right after the one before (no
// sleep between) the ms between their presents, whether it was presented whole or the scene alone, and
// whether its panel showed the frame rate or the idle line.
struct FrameLogEntry {
  double at, ms;  // ms < 0: the window slept before this frame
  bool whole, rateShown;
  double yaw, pitch, distance;  // the camera the frame was drawn with
  const char* measured;         // a measurement reached the panel in this frame: how it counted; else nullptr
};
void writeFrameLog(const std::string& path, const std::vector<FrameLogEntry>& log) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw std::runtime_error(trf("cannot write %s", tmp.c_str()));
    std::fprintf(f, "[");
    for (size_t k = 0; k < log.size(); ++k) {
      std::fprintf(f, "%s\n{\"t\": %.4f, \"ms\": ", k ? "," : "", log[k].at);
      if (log[k].ms < 0) std::fprintf(f, "null");
      else std::fprintf(f, "%.4f", log[k].ms);
      std::fprintf(f, ", \"presented\": \"%s\", \"rate_shown\": %s, \"camera\": [%.6g, %.6g, %.6g], \"measured\": ",
                   log[k].whole ? "whole" : "scene", log[k].rateShown ? "true" : "false", log[k].yaw, log[k].pitch, log[k].distance);
      if (log[k].measured) std::fprintf(f, "\"%s\"}", log[k].measured);
      else std::fprintf(f, "null}");
    }
    std::fprintf(f, "\n]\n");
    if (std::fclose(f) != 0) throw std::runtime_error(trf("cannot write %s", tmp.c_str()));
  });
}

// What the panel showed in its last frame, as JSON (--panel-log, and the browser page's tests): each widget's rectangle, the values and the
// entries typed, what was refused and why, the notice, the tooltip, whether the rate or the idle line showed,
// and the panel's scale and font size (pixels).
nlohmann::json panelLogJson(const Panel& panel, const StepInfo& info, const ParamSet& p, const LastGood& lastGood,
                            const std::string& inputError) {
  nlohmann::json j;
  j["step"] = info.id;
  for (const auto& [name, r] : panel.widgetRects()) j["widgets"][name] = {r.min.x, r.min.y, r.max.x, r.max.y};
  j["values"] = p.texts();
  j["entries"] = nlohmann::json::array();
  for (const auto& e : panel.entries())
    j["entries"].push_back({{"param", e.param}, {"typed", e.typed}, {"used", e.used}, {"taken", e.taken}});
  j["entry_errors"] = panel.entryErrors();
  j["refused"] = nlohmann::json::object();
  for (const auto& [name, r] : lastGood.refused()) j["refused"][name] = {{"value", r.value}, {"why", r.why}, {"drawn", r.drawn}};
  j["input_error"] = inputError;  // what the top of the panel says when nothing could be drawn
  j["notice"] = panel.notice();
  j["tooltip"] = panel.tooltip();
  j["rate_shown"] = panel.rateShown();
  j["scale"] = panel.scale();
  j["font_pixels"] = ImGui::GetFontSize();
  return j;
}

}  // namespace

// The window's state between two turns of its loop. The loop is a frame at a time (Window::frame) so that a
// host that owns the loop, the browser's, can call it once per animation frame.
struct Window::Loop {
  WindowOptions opt;
  Session s;
  int current = 0;
  std::string statePath;
  GLFWwindow* win = nullptr;
  UiFont font;
  std::unique_ptr<Renderer> renderer;
  Panel panel;
  std::unique_ptr<PanelImage> panelImage;
  std::unique_ptr<Presenter> presenter;
  std::unique_ptr<gl::Framebuffer> fb;
  int fbw = 0, fbh = 0, frame = 1;
  double lastFileCheck = 0;
  std::optional<Measurement> measured;  // the latest measurement of the shown step
  unsigned long version = 1, measuredVersion = 0;  // `version` counts changes of what is shown
  double sampledAt = -1e9;
  std::vector<FrameLogEntry> frameLog;
  bool continuous = false;
  int shownStep = -1;
  std::string inputError;  // the frame could not be drawn at all: why
  bool drew = false;       // the last turn drew a frame

  bool turn();
  void rescale(bool first = false);
};

// The panel, its font and the window's smallest size at the screen's content scale: at the start, and where
// it changed (the window moved to another screen, the page zoomed).
void Window::Loop::rescale(bool first) {
  const float scale = gl::contentScale(win);
  if (!first && scale == panel.scale()) return;
  panel.setScale(scale);
  if (font.setScale(scale)) ImGui_ImplOpenGL3_DestroyFontsTexture(), ImGui_ImplOpenGL3_CreateFontsTexture();
  panelImage->forget();
  const MinimumSize least = minimumSize(scale, pixelsPerUnit(win));
  glfwSetWindowSizeLimits(win, least.width, least.height, GLFW_DONT_CARE, GLFW_DONT_CARE);
  ++version, s.clock.input();
}

Window::Window(const WindowOptions& opt) : loop_(std::make_unique<Loop>()) {
  Loop& l = *loop_;
  Session& s = l.s;
  l.opt = opt;
  for (const auto& f : steps()) {
    s.steps.push_back(f());
    s.params.emplace_back(s.steps.back()->params());
    s.infos.push_back(s.steps.back()->info());
    s.lastGood.emplace_back();
  }
  // a student's window remembers; one that draws a set number of frames (tests, benches, screenshots) does not
  l.statePath = opt.frames > 0 || !opt.screenshot.empty() || !opt.remember ? "" : windowStatePath();
  if (!opt.fresh)
    for (const std::string& problem : loadWindowState(l.statePath, s.infos, s.params))
      std::fprintf(stderr, "cglab: %s\n", problem.c_str());
  if (!opt.step.empty()) {
    const std::string id = makeStep(opt.step)->info().id;  // InputError for an unknown step
    for (size_t k = 0; k < s.infos.size(); ++k)
      if (s.infos[k].id == id) l.current = int(k);
    for (const auto& a : opt.sets) s.params[size_t(l.current)].set(a);
  }
  if (!glfwInit())
    throw InputError(tr("no display for a window (set DISPLAY, or run under xvfb-run); headless: cglab render"));
  std::string tried;
  GLFWwindow* win = l.win = gl::openContextWindow(1280, 720, "CG Lab", true, gl::debugRequested(), tried);
  if (!win) {
    glfwTerminate();
    throw std::runtime_error(
        trf("GLFW could not open a window with %s (docs/architecture.md, \"GL tiers\")", tried.c_str()));
  }
  const gl::Tier tier = gl::capabilities().tier;
  glfwSwapInterval(opt.frames > 0 ? 0 : 1);
  if (gl::debugRequested()) gl::installDebugOutput();
  glfwSetWindowUserPointer(win, &s);
  // any input wakes the window; what ImGui takes is queued for it (feedImGui)
  glfwSetScrollCallback(win, onScroll);
  glfwSetCursorPosCallback(win, onCursor);
  glfwSetMouseButtonCallback(win, onMouseButton);
  glfwSetKeyCallback(win, onKey);
  glfwSetCharCallback(win, onChar);
  glfwSetDropCallback(win, onDrop);
  glfwSetWindowSizeCallback(win, [](GLFWwindow* w, int, int) { onInput(w); });
  glfwSetWindowRefreshCallback(win, [](GLFWwindow* w) { onInput(w).exposed = true; });
  glfwSetWindowFocusCallback(win, [](GLFWwindow* w, int focused) { onInput(w).events.push_back({UiEvent::Focus, focused}); });
  // the pointer leaving ends a hover and its tooltip: frames are drawn for ImGui to see it
  glfwSetCursorEnterCallback(win, [](GLFWwindow* w, int entered) { onInput(w).events.push_back({UiEvent::CursorEnter, entered}); });
  s.canQuit = opt.canQuit;

  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder
  if (const std::string why = l.font.load(panelTexts()); !why.empty())
    std::fprintf(stderr, "cglab: %s\n", trf("%s; the panel shows Chinese as '?'", why.c_str()).c_str());
  ImGui_ImplGlfw_InitForOpenGL(win, false);  // its callbacks are called from the queue
  ImGui_ImplOpenGL3_Init(tier == gl::Tier::Es30 ? "#version 300 es" : "#version 410 core");
  l.renderer = std::make_unique<Renderer>();
  l.panelImage = std::make_unique<PanelImage>();
  l.rescale(true);
  l.presenter = std::make_unique<Presenter>(win, opt.frames <= 0);
  l.fb = std::make_unique<gl::Framebuffer>(gl::Framebuffer::WindowColumns{}, 1, 1);
  glfwGetCursorPos(win, &s.cursorX, &s.cursorY);
}

bool Window::frame() { return loop_->turn(); }
bool Window::drew() const { return loop_->drew; }

// One turn of the window's loop: events taken, and a frame drawn if something changed. False: the window is done.
bool Window::Loop::turn() {
  drew = false;
  if (glfwWindowShouldClose(win) || (opt.seconds > 0 && glfwGetTime() >= opt.seconds)) return false;
  const bool animating = panel.playing() && s.params[size_t(current)].has("time");
  // the picture changed since (and this GL can count: Renderer)
  const bool due = panel.measuredOpen() && measuredVersion != version && measuringPossible();
  if (opt.frames > 0 || animating || s.clock.settling() || renderer->measurementPending()) {
    glfwPollEvents();
  } else {
    const double wait = due ? std::max(0.0, sampledAt + Panel::kSampleS - glfwGetTime()) : FrameClock::kFileCheckS;
    glfwWaitEventsTimeout(std::min(wait, FrameClock::kFileCheckS));
    continuous = false;
  }
  const int oldW = fbw, oldH = fbh;
  rescale();
  glfwGetFramebufferSize(win, &fbw, &fbh);
  if (fbw != oldW || fbh != oldH) ++version;  // a resized picture: the measured section measures it again
  const int viewW = fbw - int(panel.width());  // the scene left of the panel, same pixels as headless
  if (glfwGetWindowAttrib(win, GLFW_ICONIFIED) || fbw < 1 || fbh < 1) {  // nothing to draw into
    s.clock.idle();
    glfwWaitEvents();
    return true;
  }
  if (const MinimumSize least = minimumSize(panel.scale()); fbw < least.width || fbh < least.height) {  // a window manager that ignores the size limits
    feedImGui(s, win);
    drawTooSmall(fbw, fbh, minimumSize(panel.scale(), pixelsPerUnit(win)));
    presenter->presentWhole(false);
    s.clock.idle();
    glfwWaitEventsTimeout(FrameClock::kFileCheckS);  // --seconds still ends it
    return true;
  }
  const double now = glfwGetTime();
  if (now - lastFileCheck >= FrameClock::kFileCheckS) {  // an edited shader: rebuilt and redrawn
    lastFileCheck = now;
    if (renderer->resources().reloadChanged()) s.clock.input(), ++version;
  }
  std::optional<Measurement> arrived = renderer->poll();
  const bool fresh = arrived.has_value();  // a measurement just read back: drawn into the panel this frame
  if (fresh) measured = std::move(arrived);
  // its frame built a program, mesh or map: its GPU time is mostly that, so the frame is measured again
  if (fresh && measured->built) measuredVersion = 0;
  const bool measureNow = due && now - sampledAt >= Panel::kSampleS && !renderer->measurementPending();
  const bool goIdle = opt.frames <= 0 && !animating && s.clock.idleDue(now);
  if (!(opt.frames > 0 || animating || s.clock.settling() || measureNow || renderer->measurementPending() || fresh ||
        goIdle))
    return true;
  if (goIdle) s.clock.idle();

  fb->resize(viewW, fbh);
  Step& step = *s.steps[size_t(current)];
  ParamSet& p = s.params[size_t(current)];
  if (shownStep != current) {  // the title names the step
    shownStep = current;
    glfwSetWindowTitle(win, ("CG Lab  " + s.infos[size_t(current)].id + "  " + s.infos[size_t(current)].title).c_str());
    measured.reset();
  }
  if (!s.dropped.empty()) {  // a file dropped on the window: the step's parameter of its kind takes it, as if typed
    if (const ParamDecl* d = dropTarget(p, s.dropped)) panel.take(*d, s.dropped, p);
    else panel.notify(trf("%s: step %s reads no such file (it reads images and meshes: .png, .jpg, .obj, .gltf, .glb)",
                          s.dropped.c_str(), s.infos[size_t(current)].id.c_str()));
    s.dropped.clear(), ++version, s.clock.input();
  }

  // the mouse orbits the camera where the panel does not want it
  const ImGuiIO& io = ImGui::GetIO();
  if (s.dragX != 0 || s.dragY != 0) orbitDrag(p, s.dragX, s.dragY), ++version;
  if (!io.WantCaptureMouse && s.scroll != 0) orbitZoom(p, s.scroll), ++version;
  s.scroll = 0, s.dragX = s.dragY = 0;
  if (animating) {  // real time, wrapped to the parameter's range
    const ParamDecl& t = p.decl("time");
    double& time = p.edit("time")[0];
    time += io.DeltaTime;
    if (time > t.max) time = t.min;
    ++version;
  }

  FrameStats stats;
  inputError.clear();
  try {
    stats = s.lastGood[size_t(current)].draw(*renderer, step, p, *fb, measureNow ? Measure::Later : Measure::None);
    if (measureNow) sampledAt = now, measuredVersion = version;
  } catch (const InputError& e) {  // nothing to fall back on (a default asset that does not read): said at the top
    inputError = e.what();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbw, fbh);

  if (feedImGui(s, win)) s.clock.input();  // events left: the next frame takes them
  newImGuiFrame();
  PanelStatus status = s.clock.status();
  if (measured)  // in whole half seconds, for the reason status() gives
    status.measuredAgoS = Panel::kSampleS * std::floor((now - sampledAt) / Panel::kSampleS), status.gpuMs = measured->gpuMs;
  if (s.toggleHelp) panel.toggleHelp(), s.toggleHelp = false;
  if (s.escape && panel.helpShown()) panel.toggleHelp();
  else if (s.escape && s.canQuit) glfwSetWindowShouldClose(win, 1);
  s.escape = false;
  const int before = current;
  const auto notes = measured ? step.notes(measured->params, measured->counters) : step.notes(p, stats.unmeasured);
  if (panel.draw(s.infos, current, p, stats, status, notes, inputError, s.lastGood[size_t(current)].refused()) ||
      current != before)
    ++version, s.clock.input();
  ImGui::Render();
  // the panel's columns untouched where the screen shows the kept panel; the last frame of --frames
  // draws them, for its screenshot (read from the back buffer: llvmpipe reads a window's front as black)
  const bool last = opt.frames > 0 && frame >= opt.frames;
  if (s.exposed) presenter->exposed(), s.exposed = false;
  const bool keep = presenter->panelOnScreen() && !last;
  const bool panelDrawn = panelImage->draw(ImGui::GetDrawData(), 0, viewW, fbw - viewW, fbh, keep);
  if (font.add(panel.takeMissingGlyphs())) {  // drawn as '?' this frame, in the next one as themselves
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    panelImage->forget();
    s.clock.input();
  }
  drew = true;
  if (last) {
    if (!opt.screenshot.empty()) screenshot(opt.screenshot, fbw, fbh);
    return false;
  }
  const bool whole = !keep || panelDrawn;
  if (whole) presenter->presentWhole();
  else presenter->presentScene(viewW, fbh);
  const double done = glfwGetTime();
  if (!opt.frameLog.empty())  // kept only for --frame-log: a student's window does not grow with every frame
    frameLog.push_back({done, continuous ? 1000 * (done - s.lastSwap) : -1, whole, panel.rateShown(), p.f("cam_yaw"),
                        p.f("cam_pitch"), p.f("cam_distance"), fresh ? countingName(measured->counters.countedBy()) : nullptr});
  s.clock.drawn(done, stats.cpuMs, continuous);
  s.lastSwap = done, continuous = true;
  ++frame;
  return true;
}

const StepInfo& Window::shownStep() const { return loop_->s.infos[size_t(loop_->current)]; }
ParamSet& Window::shownParams() { return loop_->s.params[size_t(loop_->current)]; }
void Window::changed() { loop_->s.clock.input(), ++loop_->version; }
void Window::notify(const std::string& text) { loop_->panel.notify(text), changed(); }
void Window::open(const std::string& path) { loop_->s.dropped = path, changed(); }

void Window::select(const std::string& step) {
  const std::string id = makeStep(step)->info().id;  // InputError for an unknown step
  for (size_t k = 0; k < loop_->s.infos.size(); ++k)
    if (loop_->s.infos[k].id == id) loop_->current = int(k);
  changed();
}

std::vector<unsigned char> Window::scene(int& width, int& height) const {
  width = loop_->fb->width(), height = loop_->fb->height();
  return loop_->fb->readColor();
}

nlohmann::json Window::panelLog() const {
  const Loop& l = *loop_;
  return panelLogJson(l.panel, l.s.infos[size_t(l.current)], l.s.params[size_t(l.current)], l.s.lastGood[size_t(l.current)],
                      l.inputError);
}

void Window::finish() {
  Loop& l = *loop_;
  if (!l.opt.frameLog.empty()) writeFrameLog(l.opt.frameLog, l.frameLog);
  if (!l.opt.panelLog.empty()) writeTextAtomically(l.opt.panelLog, panelLog().dump(2) + "\n");
  try {
    saveWindowState(l.statePath, l.s.infos, l.s.params);
  } catch (const std::exception& e) {  // the window closes anyway: the values are lost, and the line says why
    std::fprintf(stderr, "cglab: %s\n", trf("%s: %s; the values set are not kept", l.statePath.c_str(), e.what()).c_str());
  }
  if (!l.opt.screenshot.empty()) std::printf("%s\n", trf("wrote %s", l.opt.screenshot.c_str()).c_str());
}

Window::~Window() {
  Loop& l = *loop_;
  l.fb.reset(), l.presenter.reset(), l.panelImage.reset(), l.renderer.reset();  // their GL objects, while the context is
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(l.win);
  glfwTerminate();
}

int runWindow(const WindowOptions& options) {
  Window window(options);
  while (window.frame()) {
  }
  window.finish();
  return 0;
}

}  // namespace cglab
