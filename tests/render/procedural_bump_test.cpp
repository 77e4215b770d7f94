// Step 10.1 against analytic references computed in double on the CPU from its own AOVs.
#include <gtest/gtest.h>

#include "common/gl/context.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;

namespace {

// Every render test also asserts that KHR_debug saw no GL error.
class BumpTest : public ::testing::Test {
 protected:
  void SetUp() override { errors = gl::debugErrorCount(); }
  void TearDown() override { EXPECT_EQ(gl::debugErrorCount(), errors) << gl::lastDebugError(); }
  int errors = 0;
};

struct Agreement {
  size_t covered = 0, within = 0;
  double maxDeg = 0;
};

// Angle between the `normal` AOV and `reference(pixel)` over the covered pixels.
template <class F>
Agreement compareNormal(const Render& r, F&& reference, double toleranceDeg) {
  Agreement a;
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    const double deg = angleDeg(r.at("normal", k), reference(k));
    ++a.covered;
    a.within += deg <= toleranceDeg;
    a.maxDeg = std::max(a.maxDeg, deg);
  }
  return a;
}

}  // namespace

class LectureFormula : public BumpTest, public ::testing::WithParamInterface<const char*> {};

// normal = normalize(geonormal + a·sin(b·position)), within 0.5° on at least 99 % of covered pixels.
// What bounds it: the GPU evaluates sin in float32 (llvmpipe's polynomial, ~1e-6 absolute), and b·x has
// a phase error of |b·x|·2^-24 ≈ 4e-6 rad here; both are orders below 0.5°. The 1 % allows for pixels on
// the silhouette where interpolants are extrapolated.
TEST_P(LectureFormula, NormalMatchesTheAnalyticBump) {
  const double a = 0.25, b = 100;
  const Render r = renderStep("10.1", {std::string("object=") + GetParam()}, 240, 180);
  const Agreement ag = compareNormal(
      r,
      [&](size_t k) {
        const glm::dvec3 p = r.at("position", k);
        return r.at("geonormal", k) + a * glm::dvec3(std::sin(b * p.x), std::sin(b * p.y), std::sin(b * p.z));
      },
      0.5);
  ASSERT_GT(ag.covered, r.pixels() / 10) << "the object should fill a good part of the frame";
  EXPECT_GE(double(ag.within), 0.99 * ag.covered) << "max " << ag.maxDeg << "°";
  // normal is unit length as the contract says
  for (size_t k = 0; k < r.pixels(); ++k)
    if (r.covered(k)) {
      ASSERT_NEAR(glm::length(r.at("normal", k)), 1.0, 1e-5);
    }
}

INSTANTIATE_TEST_SUITE_P(Objects, LectureFormula, ::testing::Values("torus", "sphere"));

TEST_F(BumpTest, AZeroLeavesTheNormalizedGeometricNormal) {
  for (const char* object : {"object=torus", "object=sphere"}) {
    const Render r = renderStep("10.1", {"a=0", object});
    const Agreement ag = compareNormal(r, [&](size_t k) { return r.at("geonormal", k); }, 0.01);
    EXPECT_EQ(ag.within, ag.covered) << object << ": max " << ag.maxDeg << "°";
  }
}

// The lecture's formula cannot flip a normal for a < 1/√3 (|a·sin| per component ≤ a, so
// dot(n + a·s, n) ≥ |n|² − a·√3·|n| > 0); above that it does, and surface_gradient never does.
TEST_F(BumpTest, FlipsOnlyWhereTheoryAllowsThem) {
  auto flippedShare = [](const Render& r) {
    size_t covered = 0, flipped = 0;
    for (size_t k = 0; k < r.pixels(); ++k)
      if (r.covered(k)) ++covered, flipped += glm::dot(r.at("normal", k), r.at("geonormal", k)) < 0;
    return double(flipped) / double(covered);
  };
  for (const char* object : {"object=torus", "object=sphere"}) {
    SCOPED_TRACE(object);
    const Render low = renderStep("10.1", {"a=0.57", object});
    EXPECT_EQ(flippedShare(low), 0.0);
    EXPECT_EQ(low.counters().events("flipped"), 0u);
    const Render high = renderStep("10.1", {"a=1", object});
    EXPECT_GT(flippedShare(high), 0.02);  // the failure the lecture's formula shows (design: 7.6 %)
    EXPECT_GT(high.counters().events("flipped"), 0u);
    for (const char* a : {"a=1", "a=2", "a=-2", "a=0.75"})
      for (const char* b : {"b=1", "b=100", "b=10000"}) {
        const Render g = renderStep("10.1", {"variant=surface_gradient", a, b, object}, 96, 72);
        EXPECT_EQ(flippedShare(g), 0.0) << a << " " << b;
        EXPECT_EQ(g.counters().events("flipped"), 0u) << a << " " << b;
      }
  }
}

TEST_F(BumpTest, TheDebugViewsShowTheNormals) {
  const Render r = renderStep("10.1", {"view=normal"});
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    const glm::dvec3 n = r.at("normal", k);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(r.color[4 * k + c], n[c] * 0.5 + 0.5, 1e-5);
  }
}

// No NaN or inf in any pixel or AOV at either end of every parameter's range, every enum choice, and the
// degenerate set-ups: the light on the surface, the camera inside the object, b·P beyond float32 phase.
TEST_F(BumpTest, ExtremesOfEveryRangeStayFinite) {
  std::vector<std::vector<std::string>> cases = rangeEnds("10.1");
  for (const char* variant : {"variant=lecture", "variant=surface_gradient"}) {
    cases.push_back({variant, "a=2", "b=1000000", "prec=1024"});
    cases.push_back({variant, "a=-2", "b=0"});
    cases.push_back({variant, "light_pos=0.7,0,0", "object=torus"});  // light on the torus' outer equator
    cases.push_back({variant, "light_pos=0,1,0", "object=sphere"});   // light on the sphere's pole
    cases.push_back({variant, "cam_distance=0.2", "object=sphere"});  // inside the sphere
    cases.push_back({variant, "a=1", "b=1.5707963267948966", "object=sphere"});  // N + a·sin can cancel n
  }
  expectFiniteEverywhere("10.1", cases);
}
