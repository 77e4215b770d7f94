// The course in the browser (docs/web.md): the site that `cglab web` builds (the test web.site, before these:
// tests/CMakeLists.txt), served on a free loopback port (StaticServer) and opened in Debian's headless Chromium
// through chromedriver (Browser), WebGL2 drawn by SwiftShader. Each test is a page of its own.
#include <cmath>
#include <cstring>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/commands/static_server.h"
#include "common/commands/webdriver.h"
#include "common/image/image_io.h"
#include "common/lesson/address.h"
#include "common/lesson/step.h"
#include "common/os/process.h"
#include "common/params/params.h"
#include "common/ui/panel.h"
#include "tests/support.h"
#include "tests/tiers.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kCanvasW = 1280, kCanvasH = 720;                  // device pixels, one CSS pixel each
constexpr int kSceneW = kCanvasW - int(Panel::kWidth), kSceneH = kCanvasH;  // left of the panel

std::string siteFolder() { return (test::tmpRoot() / "web-site").string(); }

class Web : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(siteFolder() + "/cglab.wasm")) << "no site in " << siteFolder() << ": the test web.site builds it";
    server_ = std::make_unique<StaticServer>(siteFolder());
    server_->start();
    browser_ = std::make_unique<Browser>(BrowserOptions{kCanvasW, kCanvasH});
  }

  // The page at `address` (#STEP?...) loaded anew, its canvas kCanvasW x kCanvasH CSS pixels of `pixelRatio`
  // device pixels each (the browser's: BrowserOptions), once it has drawn its first frame
  void open(const std::string& address, int pixelRatio = 1) {
    browser_->open("about:blank");  // a new page each time: only the address's fragment would change otherwise
    browser_->open(server_->url() + "index.html?size=" + std::to_string(kCanvasW * pixelRatio) + "x" +
                   std::to_string(kCanvasH * pixelRatio) + address);
    const char* failed = "document.getElementById('status').style.display === 'block'";  // the page says why
    const json started = !browser_->waitFor(std::string("(window.Module && Module.cglabFirstFrame) || ") + failed)
                             ? json("no frame in 120 s")
                             : browser_->run(std::string("return ") + failed +
                                             " ? 'failed: ' + document.getElementById('status').textContent : 'drawn';");
    if (started != "drawn") {
      std::string shown;
      for (const std::string& line : browser_->console()) shown += "\n  " + line;
      FAIL() << "the page at " << address << ": " << started.dump() << "; its console:" << shown;
    }
  }

  json panel() { return json::parse(browser_->run("return Module.UTF8ToString(Module._cglab_panel_log());").get<std::string>()); }

  // The scene's pixels of a frame drawn now (RGB8, top row first), as an Image of values in [0, 1]
  Image scene() {
    const json j = browser_->run(R"(
      try {
      const size = Module._malloc(8);
      const at = Module._cglab_scene(size, size + 4);
      const w = Module.getValue(size, 'i32'), h = Module.getValue(size + 4, 'i32');
      const bytes = Module.HEAPU8.subarray(at, at + w * h * 3);
      let text = '';
      for (let k = 0; k < bytes.length; k += 32768) text += String.fromCharCode.apply(null, bytes.subarray(k, k + 32768));
      Module._free(at), Module._free(size);
      return {w: w, h: h, data: btoa(text)};
      } catch (e) { return {error: e.stack}; })");
    if (j.contains("error")) ADD_FAILURE() << j["error"].get<std::string>();
    Image img;
    img.width = j["w"], img.height = j["h"], img.channels = 3;
    const std::string data = decodeBase64(j["data"].get<std::string>());
    for (const unsigned char c : data) img.pixels.push_back(float(c) / 255.0f);
    return img;
  }

  // Frames drawn until the panel shows what `ready` wants of its log (at most 30 s)
  json waitForPanel(const std::function<bool(const json&)>& ready) {
    json p;
    for (int k = 0; k < 300; ++k) {
      p = panel();
      if (ready(p)) return p;
      browser_->runAsync("requestAnimationFrame(() => requestAnimationFrame(() => done(0)));");
    }
    ADD_FAILURE() << "the panel never showed it: " << p.dump();
    return p;
  }

  // Lines of the console that are errors or warnings. Not Chromium's performance hints about its GL driver
  // ("GL Driver Message (OpenGL, Performance, ...): GPU stall due to ReadPixels"): a read-back that waits for
  // the frame is what the measured frame and these tests' own read-backs do on purpose, and whether Chromium's
  // GPU process reports it depends on its timing (it did in 2 of 9 step tests of one run, in none of others).
  std::vector<std::string> complaints() {
    std::vector<std::string> bad;
    for (const std::string& line : browser_->console())
      if ((line.rfind("SEVERE", 0) == 0 || line.rfind("WARNING", 0) == 0) &&
          line.find("GL Driver Message (OpenGL, Performance") == std::string::npos)
        bad.push_back(line);
    return bad;
  }

  void drop(const std::string& name, const std::string& bytes) {
    browser_->run(R"(
      const bytes = Uint8Array.from(atob(arguments[1]), (c) => c.charCodeAt(0));
      const transfer = new DataTransfer();
      transfer.items.add(new File([bytes], arguments[0]));
      Module.canvas.dispatchEvent(new DragEvent('drop', {dataTransfer: transfer, bubbles: true, cancelable: true}));)",
                  json::array({name, encodeBase64(bytes)}));
  }

  static std::string decodeBase64(const std::string& text) {
    std::string out;
    int bits = 0, value = 0;
    for (const char c : text) {
      const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      const char* at = std::strchr(alphabet, c);
      if (c == '=' || !at || !c) continue;
      value = value << 6 | int(at - alphabet), bits += 6;
      if (bits >= 8) out += char((value >> (bits - 8)) & 0xff), bits -= 8;
    }
    return out;
  }
  static std::string encodeBase64(const std::string& bytes) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t k = 0; k < bytes.size(); k += 3) {
      const unsigned v = unsigned((unsigned char)bytes[k]) << 16 | (k + 1 < bytes.size() ? unsigned((unsigned char)bytes[k + 1]) << 8 : 0u) |
                         (k + 2 < bytes.size() ? unsigned((unsigned char)bytes[k + 2]) : 0u);
      out += alphabet[v >> 18 & 63], out += alphabet[v >> 12 & 63];
      out += k + 1 < bytes.size() ? alphabet[v >> 6 & 63] : '=';
      out += k + 2 < bytes.size() ? alphabet[v & 63] : '=';
    }
    return out;
  }

  // A click (mouse events synthesized by WebDriver) at 80 % of the slider of `a`, of `pixelRatio` canvas pixels a
  // CSS pixel; the panel once it shows another value than the default's 0.25
  json clickAt80OfA(int pixelRatio = 1) {
    const json widget = panel()["widgets"]["a"];  // [x0, y0, x1, y1] in canvas pixels
    EXPECT_EQ(widget.size(), 4u);
    if (widget.size() != 4) return panel();
    const double x = widget[0].get<double>() + 0.8 * (widget[2].get<double>() - widget[0].get<double>());
    const double y = (widget[1].get<double>() + widget[3].get<double>()) / 2;
    browser_->mouse({{{"type", "pointerMove"}, {"x", int(x / pixelRatio)}, {"y", int(y / pixelRatio)}},
                     {{"type", "pointerDown"}, {"button", 0}}, {{"type", "pause"}, {"duration", 100}},
                     {{"type", "pointerUp"}, {"button", 0}}});
    return waitForPanel([](const json& j) { return j["values"]["a"] != "0.25"; });
  }

  std::unique_ptr<StaticServer> server_;
  std::unique_ptr<Browser> browser_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The native render on the ES 3.0 tier (Mesa's llvmpipe) of the same step, values and size
Image nativeEs30(const std::string& step, const std::vector<std::string>& sets, const std::string& name, int width = kSceneW,
                 int height = kSceneH) {
  const fs::path dir = test::scratchDir("web");
  std::vector<std::string> argv = {CGLAB_BINARY, "--gl", "es3.0", "render", step, "--size",
                                   std::to_string(width) + "x" + std::to_string(height), "-o", (dir / name).string()};
  for (const std::string& s : sets) argv.insert(argv.end(), {"--set", s});
  const Finished f = runProcess({.argv = argv, .env = {CGLAB_TIER_ENV_ES30}});
  EXPECT_TRUE(f.succeeded()) << "cglab render " << step << " failed";
  Image img = readImage((dir / (name + ".png")).string());
  if (img.channels == 4) {  // the colour alone, as the canvas's scene is read
    std::vector<float> rgb;
    for (size_t k = 0; k < img.pixels.size(); k += 4) rgb.insert(rgb.end(), {img.pixels[k], img.pixels[k + 1], img.pixels[k + 2]});
    img.pixels = rgb, img.channels = 3;
  }
  return img;
}

double psnr(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t k = 0; k < a.pixels.size(); ++k) sum += std::pow(double(a.pixels[k]) - b.pixels[k], 2);
  const double mse = sum / double(a.pixels.size());
  return mse == 0 ? INFINITY : 10 * std::log10(1 / mse);
}

// How far the page's picture of each step at its defaults is the native ES 3.0 render's, and the bound each
// step is held to. 10.1 has no texture: SwiftShader and llvmpipe rasterise and shade its torus alike, 99 % of
// its pixels within 2/255 (the issue's bound). The textured steps sample mip levels, and the GL spec leaves
// the level-of-detail approximation to the implementation (OpenGL ES 3.0, 3.8.10.1): where SwiftShader and
// llvmpipe pick other levels the texels differ, so their bounds are the measured agreement less a margin,
// stated in docs/web.md with the measurement.
struct Agreement {
  const char* step;
  double share;  // of the pixels within 2/255, at least
  double psnr;   // dB, at least
  std::vector<std::string> sets{};
  double fromX = 0;  // the columns compared: from this fraction of the width on
};

// The columns [fromX · width, width) of an image
Image rightPart(const Image& img, double fromX) {
  Image out = img;
  const int x0 = int(std::lround(fromX * img.width));
  out.width = img.width - x0, out.pixels.clear();
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < img.width; ++x)
      for (int c = 0; c < img.channels; ++c) out.pixels.push_back(img.pixels[(size_t(y) * img.width + x) * img.channels + c]);
  return out;
}
class WebStep : public Web, public ::testing::WithParamInterface<Agreement> {};

TEST_P(WebStep, AtItsDefaultsIsTheNativeEs30Render) {
  const Agreement bound = GetParam();
  std::string address = std::string("#") + bound.step, sep = "?";
  for (const std::string& set : bound.sets) address += sep + set, sep = "&";
  ASSERT_NO_FATAL_FAILURE(open(address));
  const Image web = scene();
  ASSERT_EQ(web.width, kSceneW);
  ASSERT_EQ(web.height, kSceneH);
  const Image native = nativeEs30(bound.step, bound.sets, std::string("native_") + bound.step);
  std::vector<unsigned char> bytes;  // the page's picture beside the native one, for a look when they differ
  for (const float v : web.pixels) bytes.push_back((unsigned char)std::lround(v * 255));
  writePng((test::scratchDir("web") / (std::string("web_") + bound.step + ".png")).string(), web.width, web.height, 3, bytes);
  const Image a = rightPart(native, bound.fromX), b = rightPart(web, bound.fromX);
  const double share = test::shareWithin(a, b, 2.0f / 255.0f + 1e-6f), db = psnr(a, b);
  std::printf("step %s %s from x = %.2f: %.4f %% of pixels within 2/255, PSNR %.2f dB\n", bound.step,
              address.c_str(), bound.fromX, 100 * share, db);
  EXPECT_GE(share, bound.share);
  EXPECT_GE(db, bound.psnr);
  EXPECT_EQ(complaints(), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(EveryStep, WebStep,
                         // measured on SwiftShader (Chromium 156) against llvmpipe (Mesa 22.3), docs/web.md: each bound
                         // is the measured agreement less a margin (0.5 point and 2 dB; 3 points where levels differ)
                         ::testing::Values(Agreement{"10.1", 0.99, 40}, Agreement{"10.2", 0.985, 49}, Agreement{"10.3", 0.99, 49},
                                           // the divider splits no mipmapping (left: aliased, the texel a pixel hits
                                           // turns on the last bits of its uv) from trilinear (right)
                                           Agreement{"10.4", 0.35, 13.5}, Agreement{"10.4", 0.45, 15.5, {}, 0.5},
                                           Agreement{"10.4", 0.90, 47, {"view=mip_level"}},
                                           Agreement{"10.4", 0.84, 44, {"view=mip_level"}, 0.5},
                                           Agreement{"10.5", 0.99, 57}, Agreement{"10.6", 0.99, 50}),
                         [](const auto& info) {
                           std::string n = std::string("step") + info.param.step;
                           n[6] = '_';
                           for (const std::string& s : info.param.sets) n += "_" + s.substr(s.find('=') + 1);
                           if (info.param.fromX > 0) n += "_right";
                           return n;
                         });

// A click on the slider of `a` sets it, redraws the canvas and rewrites the address
TEST_F(Web, PanelSliderChangesTheCanvasAndTheAddress) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1"));
  const Image before = scene();
  const json p = clickAt80OfA();
  const double a = std::stod(p["values"]["a"].get<std::string>());
  const ParamDecl decl = makeStep("10.1")->params()[0];
  ASSERT_EQ(decl.name, "a");
  EXPECT_NEAR((a - decl.min) / (decl.max - decl.min), 0.8, 0.05) << "a = " << a;  // where the slider was clicked
  EXPECT_LT(test::shareWithin(before, scene(), 2.0f / 255.0f), 0.9) << "the canvas did not change";
  const json shown = waitForPanel([&](const json& j) {
    return browser_->run("return location.hash;").get<std::string>() == j["address"].get<std::string>();
  });
  EXPECT_NE(shown["address"].get<std::string>().find("a=" + p["values"]["a"].get<std::string>()), std::string::npos)
      << shown["address"];
  EXPECT_EQ(complaints(), std::vector<std::string>{});
}

// On a display of two device pixels per CSS pixel (a Retina MacBook's) the canvas has twice the pixels, and the
// panel is laid out twice as large with its font rasterized at twice the size: it reads at the size it has on
// other displays, sharp. Every widget lies where it does at one pixel each, times two (expectPanelTwiceAsLarge,
// as in the native window's Window.OnATwiceDenseScreenThePanelIsTwiceAsLargeAndTakesClicks); the scene is
// the native ES 3.0 render at its size; a click at 80 % of a slider sets what it sets at one pixel each.
TEST_F(Web, OnARetinaDisplayThePanelIsTwiceAsLargeAndTakesClicks) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1"));
  const json once = panel();
  const json clickedOnce = clickAt80OfA();
  browser_ = std::make_unique<Browser>(BrowserOptions{kCanvasW, kCanvasH, {}, 2});
  ASSERT_NO_FATAL_FAILURE(open("#10.1", 2));
  EXPECT_EQ(browser_->run("return window.devicePixelRatio;"), 2);
  ASSERT_NO_FATAL_FAILURE(test::expectPanelTwiceAsLarge(once, panel()));
  const int sceneW = 2 * kCanvasW - 2 * int(Panel::kWidth), sceneH = 2 * kCanvasH;
  const Image shown = scene();
  ASSERT_EQ(shown.width, sceneW);
  ASSERT_EQ(shown.height, sceneH);
  EXPECT_GE(test::shareWithin(nativeEs30("10.1", {}, "native_retina", sceneW, sceneH), shown, 2.0f / 255.0f + 1e-6f), 0.99);
  const ParamDecl decl = makeStep("10.1")->params()[0];
  const double range = decl.max - decl.min;
  const double pixel = range / (once["widgets"]["a"][2].get<double>() - once["widgets"]["a"][0].get<double>());
  EXPECT_NEAR(std::stod(clickAt80OfA(2)["values"]["a"].get<std::string>()),
              std::stod(clickedOnce["values"]["a"].get<std::string>()), pixel)
      << "the click landed elsewhere than at one pixel each";
  EXPECT_EQ(complaints(), std::vector<std::string>{});
}

// "copy link" (a real click on the page's button) puts the address, with the values the panel shows, on the
// clipboard (read back with the permission a user would give).
TEST_F(Web, CopyLinkCopiesTheAddressWithItsValues) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1?a=0.5&b=300"));
  browser_->grant("clipboard-read");
  const json shown = waitForPanel([&](const json& j) {
    return browser_->run("return location.hash;").get<std::string>() == j["address"].get<std::string>();
  });
  const json button = browser_->run("const r = document.getElementById('copy').getBoundingClientRect();"
                                    "return [r.left + r.width / 2, r.top + r.height / 2, r.width];");
  ASSERT_GT(button[2].get<double>(), 0) << "no copy button shown";
  browser_->mouse({{{"type", "pointerMove"}, {"x", int(button[0].get<double>())}, {"y", int(button[1].get<double>())}},
                   {{"type", "pointerDown"}, {"button", 0}}, {{"type", "pointerUp"}, {"button", 0}}});
  const json copied = browser_->runAsync("navigator.clipboard.readText().then(done, (e) => done('not read: ' + e));");
  EXPECT_EQ(copied, browser_->run("return location.href;"));
  EXPECT_NE(copied.get<std::string>().find(shown["address"].get<std::string>()), std::string::npos) << copied;
  EXPECT_NE(copied.get<std::string>().find("a=0.5"), std::string::npos) << copied;
  EXPECT_EQ(complaints(), std::vector<std::string>{});
}

TEST_F(Web, AddressOpensItsValues) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1?a=0.5&b=300"));
  const json p = panel();
  EXPECT_EQ(p["values"]["a"], "0.5");
  EXPECT_EQ(p["values"]["b"], "300");
  EXPECT_EQ(p["notice"], "");
  const Image native = nativeEs30("10.1", {"a=0.5", "b=300"}, "native");
  EXPECT_GE(test::shareWithin(native, scene(), 2.0f / 255.0f + 1e-6f), 0.99);
}

// What `--set` says of a value, in English
std::string setMessage(const std::string& step, const std::string& assignment) {
  ParamSet p(makeStep(step)->params());
  try {
    p.set(assignment);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << assignment << " was taken";
  return "";
}

TEST_F(Web, BadValueInTheAddressIsSaidAndTheStepOpensAtItsDefaults) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1?a=99&zz=1&b=300"));
  const json p = panel();
  const std::string notice = p["notice"];
  for (const char* bad : {"a=99", "zz=1"})
    EXPECT_NE(notice.find(setMessage("10.1", bad)), std::string::npos) << notice;
  const ParamSet defaults(makeStep("10.1")->params());
  for (const auto& [name, text] : defaults.texts()) EXPECT_EQ(p["values"][name], text) << name;
  const Image native = nativeEs30("10.1", {}, "native");
  EXPECT_GE(test::shareWithin(native, scene(), 2.0f / 255.0f + 1e-6f), 0.99);
}

TEST_F(Web, ChineseAddressDrawsThePanelInChinese) {
  ASSERT_NO_FATAL_FAILURE(open("#10.3?lang=zh"));
  const json p = panel();
  EXPECT_EQ(p["language"], "zh");
  EXPECT_EQ(p["untranslated"], json::array());  // every text shown has its Chinese
  EXPECT_EQ(browser_->run("return document.getElementById('copy').textContent;"), "复制链接");
  EXPECT_EQ(complaints(), std::vector<std::string>{});  // a font without the glyphs would say so on stderr
}

// `cglab render --from F --link` prints the address that opens the figure's values live
TEST_F(Web, RenderLinkOpensTheFiguresValues) {
  const fs::path dir = test::scratchDir("web");
  ASSERT_TRUE(runProcess({.argv = {CGLAB_BINARY, "render", "10.1", "--set", "a=0.5", "--set", "b=300", "--set", "cam_yaw=20",
                                   "-o", (dir / "fig").string()}}).succeeded());
  const Finished link = runProcess({.argv = {CGLAB_BINARY, "render", "--from", (dir / "fig.png").string(), "--link",
                                             "--site", ""}, .captureStdout = true});
  ASSERT_TRUE(link.succeeded());
  const std::string address = link.out.substr(0, link.out.find('\n'));
  EXPECT_EQ(address, "#10.1?a=0.5&b=300&cam_yaw=20");
  ASSERT_NO_FATAL_FAILURE(open(address));
  const json p = panel();
  EXPECT_EQ(p["values"]["a"], "0.5");
  EXPECT_EQ(p["values"]["b"], "300");
  EXPECT_EQ(p["values"]["cam_yaw"], "20");
}

// Every step opens with its panel in either language: the language the address asks for, every text shown
// translated (none left in English under zh), nothing on the console
TEST_F(Web, EveryStepOpensInBothLanguages) {
  for (const auto& make : steps())
    for (const std::string lang : {"zh", "en"}) {
      const std::string id = make()->info().id;
      ASSERT_NO_FATAL_FAILURE(open("#" + id + "?lang=" + lang));
      const json p = panel();
      EXPECT_EQ(p["step"], id);
      EXPECT_EQ(p["language"], lang) << id;
      EXPECT_EQ(p["untranslated"], json::array()) << id << " " << lang;
      EXPECT_EQ(p["input_error"], "") << id << " " << lang;
      EXPECT_FALSE(p["widgets"].empty()) << id << " " << lang << ": no widget drawn";
      EXPECT_EQ(complaints(), std::vector<std::string>{}) << id << " " << lang;
    }
}

// An address edited in place (a hashchange, no new page) is opened: its step, values and language
TEST_F(Web, EditedAddressIsOpened) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1"));
  browser_->run("location.hash = '#10.2?normal_map=stone_height&lang=zh';");
  const json p = waitForPanel([](const json& j) { return j["step"] == "10.2" && j["language"] == "zh"; });
  EXPECT_EQ(p["values"]["normal_map"], "stone_height");
  EXPECT_EQ(p["notice"], "");
}

// A normal map of one tilted normal, (0.6, 0, 0.8), as RGB = (N + 1) / 2
std::string tiltedNormalMap() {
  const std::string path = (test::scratchDir("web") / "tilted_normal.png").string();
  std::vector<unsigned char> rgb;
  for (int k = 0; k < 64 * 64; ++k) rgb.insert(rgb.end(), {204, 128, 230});
  writePng(path, 64, 64, 3, rgb);
  return slurp(path);
}

TEST_F(Web, DroppedNormalMapChangesThePicture) {
  ASSERT_NO_FATAL_FAILURE(open("#10.2"));
  const Image before = scene();
  drop("tilted_normal.png", tiltedNormalMap());
  const json p = waitForPanel([](const json& j) { return j["values"]["normal_map"] != "stone_normal"; });
  EXPECT_EQ(p["values"]["normal_map"], "/.glfw_dropped_files/tilted_normal.png");
  EXPECT_EQ(p["refused"], json::object());
  EXPECT_LT(test::shareWithin(before, scene(), 2.0f / 255.0f), 0.9) << "the canvas did not change";
  EXPECT_EQ(complaints(), std::vector<std::string>{});
}

// The page's "open a file…" picker takes a file as a drop does (its change event, with the file set)
TEST_F(Web, PickedNormalMapChangesThePicture) {
  ASSERT_NO_FATAL_FAILURE(open("#10.2"));
  const Image before = scene();
  browser_->run(R"(
    const bytes = Uint8Array.from(atob(arguments[0]), (c) => c.charCodeAt(0));
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], 'tilted_normal.png'));
    const input = document.getElementById('file');
    input.files = transfer.files;
    input.dispatchEvent(new Event('change'));)",
                json::array({encodeBase64(tiltedNormalMap())}));
  const json p = waitForPanel([](const json& j) { return j["values"]["normal_map"] != "stone_normal"; });
  EXPECT_EQ(p["values"]["normal_map"], "/picked/tilted_normal.png");
  EXPECT_EQ(p["refused"], json::object());
  EXPECT_LT(test::shareWithin(before, scene(), 2.0f / 255.0f), 0.9) << "the canvas did not change";
}

// Touch (WebDriver's touch pointers): one finger dragged over the picture orbits, two pinched apart zoom in
TEST_F(Web, TouchDragOrbitsAndPinchZooms) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1"));
  auto finger = [](const std::string& id, json actions) {
    return json{{"type", "pointer"}, {"id", id}, {"parameters", {{"pointerType", "touch"}}}, {"actions", actions}};
  };
  auto move = [](int x, int y, int ms = 0) { return json{{"type", "pointerMove"}, {"x", x}, {"y", y}, {"duration", ms}, {"origin", "viewport"}}; };
  const json down = {{"type", "pointerDown"}, {"button", 0}}, up = {{"type", "pointerUp"}, {"button", 0}};
  browser_->actions(json::array({finger("one", {move(300, 300), down, move(400, 300, 300), up})}));
  const json orbited = waitForPanel([](const json& j) { return j["values"]["cam_yaw"] != "0"; });
  EXPECT_EQ(orbited["values"]["cam_distance"], "2.6") << "a drag is no pinch";
  browser_->actions(json::array({finger("one", {move(400, 300), down, move(300, 300, 300), up}),
                                 finger("two", {move(450, 300), down, move(550, 300, 300), up})}));
  const json zoomed = waitForPanel([](const json& j) { return j["values"]["cam_distance"] != "2.6"; });
  EXPECT_LT(std::stod(zoomed["values"]["cam_distance"].get<std::string>()), 2.6) << "spread apart, the fingers zoom in";
}

// One notch of the wheel toward the user (100 pixels, as browsers give it) zooms out one step, as in the
// native window (orbitZoom: the distance over 0.9 a notch)
TEST_F(Web, WheelNotchZoomsAsTheWindowDoes) {
  ASSERT_NO_FATAL_FAILURE(open("#10.1"));
  browser_->actions(json::array({{{"type", "wheel"}, {"id", "wheel"},
                                  {"actions", {{{"type", "scroll"}, {"x", 300}, {"y", 300}, {"deltaX", 0}, {"deltaY", 100},
                                                {"origin", "viewport"}}}}}}));
  const json p = waitForPanel([](const json& j) { return j["values"]["cam_distance"] != "2.6"; });
  EXPECT_NEAR(std::stod(p["values"]["cam_distance"].get<std::string>()), 2.6 / 0.9, 1e-3);
}

TEST_F(Web, CorruptDroppedNormalMapShowsTheReadersMessage) {
  ASSERT_NO_FATAL_FAILURE(open("#10.2"));
  const Image before = scene();
  drop("broken_normal.png", "this is not a PNG file\n");
  const json p = waitForPanel([](const json& j) { return j["refused"].contains("normal_map"); });
  const std::string why = p["refused"]["normal_map"]["why"];
  EXPECT_NE(why.find("image '/.glfw_dropped_files/broken_normal.png' cannot be read"), std::string::npos) << why;
  EXPECT_EQ(p["refused"]["normal_map"]["drawn"], "stone_normal");
  EXPECT_GE(test::shareWithin(before, scene(), 2.0f / 255.0f + 1e-6f), 0.999) << "the last good picture is not kept";
}

}  // namespace
}  // namespace cglab
