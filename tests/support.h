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

#include "common/app/headless.h"
#include "tests/nan_max.h"

namespace cglab::test {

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
inline void expectFiniteEverywhere(const std::string& step, const std::vector<std::vector<std::string>>& cases) {
  for (const auto& c : cases) {
    std::string label;
    for (const auto& s : c) label += s + " ";
    SCOPED_TRACE(label);
    const Render r = renderStep(step, c, 64, 48);
    EXPECT_TRUE(allFinite(r.color));
    for (const auto& [name, data] : r.aovs) EXPECT_TRUE(allFinite(data)) << name;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (r.covered(k) && r.aovs.count("normal")) {
        ASSERT_NEAR(glm::length(r.at("normal", k)), 1.0, 1e-4);
      }
    }
  }
}

}  // namespace cglab::test
