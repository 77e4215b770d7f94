// Helpers shared by the tests: headless renders of a step with its AOVs, and per-pixel access.
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/commands/headless.h"
#include "common/scene/camera.h"
#include "common/measure/statistics.h"

namespace cglab::test {

// The start of the shell command that runs a window under Xvfb (`xvfb-run -a -s '-noreset -screen 0 WxHxD'`). Under the
// sanitizers the window's own exit goes without LeakSanitizer: its tracer crashed there stopping Mesa's and
// GLX's threads ("LeakSanitizer has encountered a fatal error") in 2 of the 20 windows of one run, as it does
// in the render label's renders (./cglab). What the window runs is leak-checked in process by the panel tests.
// (-noreset: the X server keeps its resources when its last client goes, so that one set with xrdb before the
// window opens is there when it does.)
inline std::string xvfbRun(const std::string& screen = "1280x720x24") {
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
  return "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-noreset -screen 0 " + screen + "'";
#endif
#endif
  return "xvfb-run -a -s '-noreset -screen 0 " + screen + "'";
}

// The tests' scratch root: $CGLAB_TEST_TMP, else the build tree's test-tmp. The mutation check gives each of
// its runs a root of its own, so that they never write over the files of the same test run beside them.
inline std::filesystem::path tmpRoot() {
  const char* env = std::getenv("CGLAB_TEST_TMP");
  const std::filesystem::path root = env && *env ? env : CGLAB_TEST_TMP;
  std::filesystem::create_directories(root);
  return root;
}

// A scratch folder of this test's own, tmpRoot()/<area>/<test name>: ctest runs tests in parallel.
inline std::filesystem::path scratchDir(const std::string& area) {
  const std::filesystem::path dir = tmpRoot() / area /
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  return dir;
}

// `text` written to scratchDir(area)/name; returns the path.
inline std::string writeScratchFile(const std::string& area, const std::string& name, const std::string& text) {
  const std::filesystem::path file = scratchDir(area) / name;
  std::ofstream(file) << text;
  return file.string();
}

struct Render {
  int w = 0, h = 0;
  std::vector<float> color;                         // RGBA32F, as the shader wrote it
  Measured counters() const { return stats.measured.value().counters; }
  std::map<std::string, std::vector<float>> aovs;  // RGBA32F, A = coverage
  FrameStats stats;
  glm::dvec3 at(const std::string& aov, size_t pixel) const {
    const auto& v = aovs.at(aov);
    return {v[4 * pixel], v[4 * pixel + 1], v[4 * pixel + 2]};
  }
  bool covered(size_t pixel) const { return aovs.begin()->second[4 * pixel + 3] > 0.5f; }
  size_t pixels() const { return size_t(w) * h; }
};

// Renders `step` with --set assignments: the colour pass and every AOV the step writes.
inline Render renderStep(const std::string& step, const std::vector<std::string>& sets, int w = 160, int h = 120) {
  PreparedStep s = prepare(step, sets);
  Headless& hl = Headless::get();
  gl::Framebuffer fb(w, h, gl::ColorFormat::Float);
  Render r;
  r.w = w, r.h = h;
  r.stats = hl.draw(*s.step, s.params, fb, Measure::Now);
  r.color = fb.readColorFloat();
  for (const auto& a : s.step->aovs()) r.aovs[a] = hl.renderer().renderAov(*s.step, s.params, fb, a);
  return r;
}

// The picture against the lecture's ADS light of the `normal` AOV: per pixel, from the `normal` and `eyepos`
// AOVs and the light placed by the view (the default light_pos 5,2,2), in double,
//   colour = g·m_a + m_d·max(N·L, 0) + m_s·max(N·H, 0)^(3·shininess),  L, V = to the light, to the eye, H = L+V
// with the textbook's gold (Utils.java: ambient 0.2473 0.1995 0.0745, diffuse 0.7516 0.6065 0.2265, specular
// 0.6283 0.5558 0.3661, shininess 51.2), global ambient 0.7 and a white light of no ambient. The shader's
// float32 N, L, H (~1e-7) through the steepest part of the highlight, d colour / d cos = 0.63·153.6·cos^152.6
// < 97, bound the agreement to ~1e-5.
struct AdsAgreement {
  size_t covered = 0, lit = 0;  // lit: N·L > 0.1
  double worst = 0;             // largest |colour − expected| over the channels; NaN propagates
};
inline AdsAgreement compareWithLectureAds(const Render& r, const Camera& cam) {
  const glm::dvec3 ma(0.2473, 0.1995, 0.0745), md(0.7516, 0.6065, 0.2265), ms(0.6283, 0.5558, 0.3661);
  const double exponent = 3 * 51.2, g = 0.7;
  const glm::dvec3 light = glm::dvec3(glm::dmat4(cam.view) * glm::dvec4(5, 2, 2, 1));
  AdsAgreement a;
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    const glm::dvec3 N = glm::normalize(r.at("normal", k)), p = r.at("eyepos", k);
    const glm::dvec3 L = glm::normalize(light - p), V = glm::normalize(-p), H = glm::normalize(L + V);
    const glm::dvec3 expected =
        g * ma + md * std::max(glm::dot(N, L), 0.0) + ms * std::pow(std::max(glm::dot(N, H), 0.0), exponent);
    for (int c = 0; c < 3; ++c) a.worst = nanMax(a.worst, std::abs(r.color[4 * k + c] - expected[c]));
    ++a.covered, a.lit += glm::dot(N, L) > 0.1;
  }
  return a;
}

inline double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
}

inline bool allFinite(const std::vector<float>& v) {
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// One --set list per parameter end and per enum choice of `step` (image and mesh inputs keep their default).
inline std::vector<std::vector<std::string>> rangeEnds(const std::string& step) {
  std::vector<std::vector<std::string>> cases;
  const ParamSet params(makeStep(step)->params());
  for (const auto& d : params.decls()) {
    if (d.type == ParamType::Enum)
      for (const auto& c : d.choices) cases.push_back({d.name + "=" + c});
    else if (!d.isText())
      for (double v : {d.min, d.max}) cases.push_back({d.name + "=" + d.format({v, v, v})});
  }
  return cases;
}

// Renders every case small and asserts no NaN or inf in the colour or any AOV, and a unit `normal`.
// Some cases legitimately cover nothing (the camera inside a culled sphere), so the floor is over the cases:
// most of them must draw the object, or the unit-length check runs on no pixel.
inline void expectFiniteEverywhere(const std::string& step, const std::vector<std::vector<std::string>>& cases) {
  size_t drawn = 0;
  for (const auto& c : cases) {
    std::string label;
    for (const auto& s : c) label += s + " ";
    SCOPED_TRACE(label);
    const Render r = renderStep(step, c, 64, 48);
    EXPECT_TRUE(allFinite(r.color));
    for (const auto& [name, data] : r.aovs) EXPECT_TRUE(allFinite(data)) << name;
    size_t covered = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (!r.covered(k)) continue;
      ++covered;
      if (r.aovs.count("normal")) {
        ASSERT_NEAR(glm::length(r.at("normal", k)), 1.0, 1e-4);
      }
    }
    drawn += covered >= r.pixels() / 20;
  }
  EXPECT_GE(drawn, cases.size() / 2) << "fewer than half of the cases drew the object on a twentieth of the frame";
}

// Two panel logs (--panel-log, the page's cglab_panel_log) of one step at scale 1 and at scale 2: the font twice
// the size, and every widget at twice its place. ImGui rounds each row's height and each item's position to
// whole pixels, so an item at twice the size may sit a pixel off twice its place, and the rows' offsets may add
// up down the panel: within 4 px (measured: at most 1 px over 10.1's 11 widgets). The rate line's right end
// is left out: it ends where its digits, measured, end.
inline void expectPanelTwiceAsLarge(const nlohmann::json& once, const nlohmann::json& twice) {
  constexpr double kRounding = 4;
  EXPECT_EQ(twice["scale"], 2.0);
  EXPECT_EQ(twice["font_pixels"], 2 * once["font_pixels"].get<double>());
  ASSERT_TRUE(once["widgets"].is_object());
  for (const auto& [name, r] : once["widgets"].items()) {
    ASSERT_TRUE(twice["widgets"].contains(name)) << name;
    for (size_t k = 0; k < (name == "(cost)" ? 2u : 4u); ++k)
      EXPECT_NEAR(twice["widgets"][name][k].get<double>(), 2 * r[k].get<double>(), kRounding) << name << " [" << k << "]";
  }
}

}  // namespace cglab::test
