// Step 10.1 against references computed in double on the CPU: from the mesh and the camera (a ray cast
// through every pixel), and from the step's own AOVs where a test is about the shader's arithmetic only.
#include <gtest/gtest.h>

#include <optional>

#include "common/gl/context.h"
#include "common/scene/geometry.h"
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
    a.maxDeg = nanMax(a.maxDeg, deg);
  }
  return a;
}

// What the rasterizer sees at a pixel centre, found on the CPU: the nearest triangle of the mesh the step
// draws hit by the ray through the centre, and there the perspective-correct interpolation of the vertex
// position and normal (the ray's barycentrics are exactly those).
struct Hit {
  glm::dvec3 position, normal;  // object space; the normal interpolated, not normalized
};
std::optional<Hit> castRay(const MeshData& m, const glm::dvec3& from, const glm::dvec3& dir) {
  std::optional<Hit> best;
  double nearest = 1e300;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const glm::dvec3 p0 = m.positions[i0], e1 = glm::dvec3(m.positions[i1]) - p0, e2 = glm::dvec3(m.positions[i2]) - p0;
    const glm::dvec3 q = glm::cross(dir, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-14) continue;  // the ray runs along the triangle's plane
    const glm::dvec3 s = from - p0;
    const double u = glm::dot(s, q) / det;
    if (u < 0 || u > 1) continue;
    const glm::dvec3 r = glm::cross(s, e1);
    const double v = glm::dot(dir, r) / det, dist = glm::dot(e2, r) / det;
    if (v < 0 || u + v > 1 || dist <= 0 || dist >= nearest) continue;
    nearest = dist;
    const double w = 1 - u - v;
    best = Hit{from + dist * dir, w * glm::dvec3(m.normals[i0]) + u * glm::dvec3(m.normals[i1]) + v * glm::dvec3(m.normals[i2])};
  }
  return best;
}

}  // namespace

class LectureFormula : public BumpTest, public ::testing::WithParamInterface<std::tuple<const char*, const char*>> {};

// The bump from the mesh and the camera alone: per pixel centre a ray cast on the CPU into the mesh 10.1
// draws (torus(0.5, 0.2, prec) or sphere(prec)), the vertex normal interpolated and turned into camera space
// by the view, then with d = a·sin(b·P), P the hit's object-space position (the lecture adds it to the
// camera-space normal as it is):
//   lecture:           N = normalize(n + d)
//   surface_gradient:  N = normalize(n̂ + d − (d·n̂)·n̂), n̂ = normalize(n): d's part in the tangent plane.
// Nothing here comes from the shader's outputs but the normal it wrote. What bounds 0.05° on 99 %: float32
// interpolation and sin (phase error |b·P|·2^-24 ≈ 4e-6 rad here; measured worst 0.008°); the 1 % are
// silhouette pixels, where a pixel centre and the rasterizer's coverage rule can disagree about the hit.
TEST_P(LectureFormula, NormalMatchesTheAnalyticBump) {
  const auto [object, variant] = GetParam();
  const double a = 0.25, b = 100;
  const int w = 160, h = 120;
  const std::vector<std::string> sets = {std::string("object=") + object, std::string("variant=") + variant};
  const Render r = renderStep("10.1", sets, w, h);
  const PreparedStep s = prepare("10.1", sets);
  const int prec = s.params.i("prec");
  const Camera cam = orbitCamera(s.params, float(w) / float(h));
  const MeshData mesh = std::string(object) == "torus" ? torus(0.5f, 0.2f, prec, Position | Normal) : sphere(prec, Position | Normal);
  const glm::dmat4 view(cam.view), invViewProj = glm::inverse(glm::dmat4(cam.proj) * view);
  const glm::dvec3 eye(cam.eye);
  const bool projected = std::string(variant) == "surface_gradient";
  size_t both = 0, within = 0, onlyOne = 0;
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t k = size_t(y) * w + x;  // AOV rows run top first
      const glm::dvec4 far = invViewProj * glm::dvec4(2 * (x + 0.5) / w - 1, 1 - 2 * (y + 0.5) / h, 1, 1);
      const std::optional<Hit> hit = castRay(mesh, eye, glm::normalize(glm::dvec3(far) / far.w - eye));
      if (hit.has_value() != r.covered(k)) {
        ++onlyOne;
        continue;
      }
      if (!hit) continue;
      ++both;
      const glm::dvec3 n = glm::dmat3(view) * hit->normal, P = hit->position, nHat = glm::normalize(n);
      const glm::dvec3 d = a * glm::dvec3(std::sin(b * P.x), std::sin(b * P.y), std::sin(b * P.z));
      const glm::dvec3 expected = projected ? nHat + d - glm::dot(d, nHat) * nHat : n + d;
      const double deg = angleDeg(r.at("normal", k), expected);
      worst = nanMax(worst, deg);
      within += deg <= 0.05;
    }
  std::printf("%s %s: %zu pixels, %zu within 0.05°, worst %.3f°, %zu covered in one only\n", object, variant, both,
              within, worst, onlyOne);
  ASSERT_GT(both, size_t(w) * h / 10) << "the object should fill a good part of the frame";
  EXPECT_TRUE(std::isfinite(worst));
  EXPECT_GE(double(within), 0.99 * double(both));
  EXPECT_LT(double(onlyOne), 0.02 * double(both)) << "the outline the CPU finds is the one rendered";
  for (size_t k = 0; k < r.pixels(); ++k)  // unit length, as the contract says
    if (r.covered(k)) {
      ASSERT_NEAR(glm::length(r.at("normal", k)), 1.0, 1e-5);
    }
}

INSTANTIATE_TEST_SUITE_P(Objects, LectureFormula,
                         ::testing::Combine(::testing::Values("torus", "sphere"),
                                            ::testing::Values("lecture", "surface_gradient")));

// a = 0: N = normalize(n) in both variants. The floor of a tenth of the frame: a test over no pixel passes.
TEST_F(BumpTest, AZeroLeavesTheNormalizedGeometricNormal) {
  for (const char* variant : {"variant=lecture", "variant=surface_gradient"})
    for (const char* object : {"object=torus", "object=sphere"}) {
      SCOPED_TRACE(std::string(variant) + " " + object);
      const Render r = renderStep("10.1", {"a=0", object, variant});
      const Agreement ag = compareNormal(r, [&](size_t k) { return r.at("geonormal", k); }, 0.01);
      EXPECT_GT(ag.covered, r.pixels() / 10) << "the object must fill a good part of the frame";
      EXPECT_EQ(ag.within, ag.covered) << "max " << ag.maxDeg << "°";
    }
}

// The picture is the lecture's ADS light of the bumped normal (compareWithLectureAds, tests/support.h). What
// bounds 1e-4: float32 through the highlight, ~1e-5.
TEST_F(BumpTest, ShadingIsTheLecturesAdsOfTheBumpedNormal) {
  for (const char* variant : {"variant=lecture", "variant=surface_gradient"}) {
    SCOPED_TRACE(variant);
    const std::vector<std::string> sets = {variant, "a=0.5", "b=30"};
    const Render r = renderStep("10.1", sets, 160, 120);
    const AdsAgreement a = compareWithLectureAds(r, orbitCamera(prepare("10.1", sets).params, 160.0f / 120.0f));
    EXPECT_GT(a.covered, r.pixels() / 10) << "the torus must fill a good part of the frame";
    EXPECT_GT(a.lit, a.covered / 4) << "the light must reach a good part of it";
    std::printf("%s: worst %.3g over %zu pixels\n", variant, a.worst, a.covered);
    EXPECT_LT(a.worst, 1e-4);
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
  size_t covered = 0;
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    ++covered;
    const glm::dvec3 n = r.at("normal", k);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(r.color[4 * k + c], n[c] * 0.5 + 0.5, 1e-5);
  }
  EXPECT_GT(covered, r.pixels() / 10) << "the torus must fill a good part of the frame";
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
