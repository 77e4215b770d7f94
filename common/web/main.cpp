// The browser's program (docs/web.md): the window of `cglab run` (common/lesson/window.h) in the page's canvas,
// a frame at a time from the browser's animation loop, its step and values in the page's address
// (common/lesson/address.h). The page (common/web/index.html) calls the functions below; nothing of a step is
// written again in JavaScript.
#include <emscripten.h>
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "common/gl/gl.h"
#include "common/gl/tier.h"
#include "common/i18n/text.h"
#include "common/lesson/address.h"
#include "common/lesson/step.h"
#include "common/lesson/window.h"
#include "common/measure/statistics.h"
#include "common/params/params.h"

namespace {

using namespace cglab;

std::unique_ptr<Window> g_window;
std::string g_address;      // the address the page shows, as last written or read
double g_addressAt = -1e9;  // s, when it was written: at most a few a second (a drag changes every frame)
std::string g_shownKey;     // the step, revision of its values and language the address was last made for
bool g_firstFrame = false;

std::string pageFragment() { return emscripten_run_script_string("location.hash"); }

std::string shownAddress() {
  return formatAddress(g_window->shownStep().id, g_window->shownParams(), languageCode(language()));
}

// What the address says, shown: its step, then its values on that step's defaults. A value the step refuses
// (unknown, out of range, not a number) is said in the panel, as `--set` says it, and the step opens at its
// defaults.
void open(const Address& a) {
  std::string problems;
  auto refused = [&](const std::string& why) { problems += (problems.empty() ? "" : "; ") + why; };
  if (!a.lang.empty()) {
    try {
      setLanguage(parseLanguage(a.lang));
    } catch (const InputError& e) {
      refused(e.what());
    }
  }
  if (!a.step.empty()) {
    try {
      g_window->select(a.step);
    } catch (const InputError& e) {
      refused(e.what());
    }
  }
  ParamSet& p = g_window->shownParams();
  p.reset();
  for (const auto& [name, value] : a.values) {
    try {
      p.set(name + "=" + value);
    } catch (const InputError& e) {
      refused(e.what());
    }
  }
  if (!problems.empty()) {
    p.reset();
    g_window->notify(trf("address: %s; the step is shown at its defaults", problems.c_str()));
  }
  g_window->changed();
  g_address = pageFragment();
}

// The address follows the panel: rewritten in place (no history entry), a few times a second at most
// (Chromium refuses a page more than some hundred rewrites in ten seconds).
void followPanel() {
  const double now = glfwGetTime();
  const std::string key = g_window->shownStep().id + "@" + std::to_string(g_window->shownParams().revision()) + "@" +
                          languageCode(language());
  if (key == g_shownKey || now - g_addressAt < 0.25) return;  // an idle frame formats nothing
  g_shownKey = key;
  const std::string address = shownAddress();
  if (address == g_address) return;
  EM_ASM({ history.replaceState(null, document.title, UTF8ToString($0)); }, address.c_str());
  g_address = address, g_addressAt = now;
}

void tick() {
  try {
    g_window->frame();
  } catch (const std::exception& e) {  // the page can do no more; it says why
    std::fprintf(stderr, "cglab: %s\n", e.what());
    EM_ASM({ Module.cglabFailed(UTF8ToString($0)); }, e.what());
    emscripten_cancel_main_loop();
    return;
  }
  if (g_window->drew() && !g_firstFrame) {
    g_firstFrame = true;
    EM_ASM({ Module.cglabFirstFrame = performance.now(); });
  }
  followPanel();
}

}  // namespace

extern "C" {

// What the panel shows (the window's --panel-log) with the address and the language, as JSON.
EMSCRIPTEN_KEEPALIVE const char* cglab_panel_log() {
  static std::string text;
  nlohmann::json j = g_window->panelLog();
  j["address"] = shownAddress();
  j["language"] = languageCode(language());
  j["untranslated"] = untranslated();  // texts the catalogues lack, shown in English
  text = j.dump();
  return text.c_str();
}

// A text of the page's own (its buttons) in the language the panel shows.
EMSCRIPTEN_KEEPALIVE const char* cglab_text(const char* en) {
  static std::string text;
  text = tr(en);  // a copy: in English tr() may give back the argument, a temporary here
  return text.c_str();
}

// The address was edited (hashchange): shown, unless it is the one the page wrote itself.
EMSCRIPTEN_KEEPALIVE void cglab_address_changed() {
  if (pageFragment() != g_address) open(parseAddress(pageFragment()));
}

// A file the page's picker put into the browser's file system, for the shown step (as if dropped on the canvas).
EMSCRIPTEN_KEEPALIVE void cglab_open(const char* path) { g_window->open(path); }

// The canvas's size in device pixels (the page's size times its pixel ratio).
EMSCRIPTEN_KEEPALIVE void cglab_resize(int width, int height) {
  glfwSetWindowSize(glfwGetCurrentContext(), width, height);
  g_window->changed();
}

// A frame drawn now, and its scene's pixels (RGB8, top row first) in a buffer the page frees; for the tests.
EMSCRIPTEN_KEEPALIVE unsigned char* cglab_scene(int* width, int* height) {
  g_window->changed();
  g_window->frame();
  const std::vector<unsigned char> rgb = g_window->scene(*width, *height);
  auto* out = static_cast<unsigned char*>(std::malloc(rgb.size()));
  std::copy(rgb.begin(), rgb.end(), out);
  return out;
}

// `frames` frames drawn one after the other, each waited for and timed alone, and their median in ms: `cglab
// bench web` times the page's frames so, as it times the bare WebGL2 page's (tools/bare_webgl.html). A frame is
// waited for by reading one of its pixels: Chromium's glFinish returns before the frame is drawn. The median,
// as `cglab bench speed` takes it: one frame in Panel::kSampleS is the measured one, with its counting passes.
EMSCRIPTEN_KEEPALIVE double cglab_frames(int frames) {
  std::vector<double> ms;
  unsigned char pixel[4];
  for (int k = 0; k < frames; ++k) {
    const auto start = std::chrono::steady_clock::now();
    g_window->changed();
    g_window->frame();
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return quantile(ms, 0.5);
}

}  // extern "C"

int main() {
  setenv("CGLAB_ASSETS", "/assets", 1);  // where the site's package puts the assets (`cglab web`)
  gl::requestTier(gl::Tier::Es30);        // WebGL2 is OpenGL ES 3.0 (Emscripten's GLFW makes it whatever is asked)
  const Address address = parseAddress(pageFragment());
  if (!address.lang.empty()) {  // before the panel's first frame
    try {
      setLanguage(parseLanguage(address.lang));
    } catch (const InputError&) {  // said by open()
    }
  }
  WindowOptions options;
  options.fresh = true, options.remember = false, options.canQuit = false;  // the address keeps the values
  try {
    g_window = std::make_unique<Window>(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: %s\n", e.what());
    EM_ASM({ Module.cglabFailed(UTF8ToString($0)); }, e.what());
    return 1;
  }
  open(address);
  EM_ASM({ Module.cglabStarted(); });
  emscripten_set_main_loop(tick, 0, false);
  return 0;
}
