// Step 10.6 against references computed on the CPU: the exact first intersection of each pixel's view ray with
// the bilinear height field, in double (chapters/10_surface_detail/parallax_plane.h), the march's bounds on
// its own lookups, and normal mapping itself at height_scale = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "chapters/10_surface_detail/parallax_plane.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;

namespace {

const std::vector<std::string> kModes = {"none", "parallax", "offset_limited", "steep", "occlusion", "relief"};

// The wall seen from 45° to its normal (yaw 45 about y; the wall faces +z), a camera close enough that the
// wall fills the frame.
const std::vector<std::string> kWall45 = {"cam_yaw=45", "cam_pitch=0", "cam_distance=2.2"};

// The covered pixels a 320×240 frame of the wall at 45° must at least have: it covers ~70 %.
constexpr size_t kMinWallPixels = 30000;

UvError uvError(std::vector<std::string> sets, int w = 320, int h = 240) {
  PreparedStep s = prepare("10.6", sets);
  const UvError e = measureUvError(Headless::get().renderer(), *s.step, s.params, w, h);
  EXPECT_GT(e.texels.size(), kMinWallPixels * w * h / (320 * 240)) << "the wall should cover much of the frame";
  return e;
}

// A frame's covered pixels as the CPU sees them, in double: the plane point p (object space) and its st,
// V = the unit vector toward the eye in tangent space (T = +x, B = ∂P/∂v = −z, N = +y of planeGrid), the
// shader's shifted st (the uv AOV), the march's layer count n(V.z), and the exact hit.
struct Ray {
  glm::dvec2 st, shifted;
  glm::dvec3 V;
  int layers = 0;
  ExactHit exact;
};
struct Rays {
  HeightField f;
  ParallaxPlane plane;
  double s = 0;
  glm::dvec2 texels{0};  // of the height map
  std::vector<Ray> rays;
  // d(st): the depth below the plane, a fraction of |s|, of the bilinear level 0
  double depth(glm::dvec2 st) const { return s < 0 ? f.sample(st, 0) : 1 - f.sample(st, 0); }
  // the st moved per relief descended along V, P = stPerUnit·|s|·V.xy / V.z (V.z ≥ 1e-3)
  glm::dvec2 perRelief(glm::dvec3 V, bool divide = true) const {
    return plane.stPerUnit() * std::abs(s) * glm::dvec2(V) / (divide ? std::max(V.z, 1e-3) : 1.0);
  }
};
Rays rays(const std::vector<std::string>& sets, int w = 320, int h = 240) {
  const PreparedStep ps = prepare("10.6", sets);
  Renderer& r = Headless::get().renderer();
  gl::Framebuffer fb(w, h, gl::ColorFormat::Float);
  const std::vector<float> uv = r.renderAov(*ps.step, ps.params, fb, "uv"), pos = r.renderAov(*ps.step, ps.params, fb, "position");
  const gl::Texture& map = r.resources().texture(ps.params, heightParam(ps.params), heightOptions(ps.params));
  Rays fr{readHeightField(map, false), parallaxPlane(ps.params, map.width, map.height), ps.params.f("height_scale"), {}, {}};
  fr.f.wrapU = fr.f.wrapV = ps.params.choice("surface") == "wall";
  fr.texels = glm::dvec2(fr.f.width(), fr.f.height());
  const glm::dvec3 eye(glm::inverse(glm::dmat4(fr.plane.model)) *
                       glm::dvec4(glm::dvec3(orbitCamera(ps.params, float(w) / float(h)).eye), 1.0));
  const int minLayers = ps.params.i("min_layers"), maxLayers = ps.params.i("max_layers");
  for (size_t k = 0; k < size_t(w) * h; ++k) {
    if (pos[4 * k + 3] < 0.5f) continue;
    const glm::dvec3 p(pos[4 * k], pos[4 * k + 1], pos[4 * k + 2]), toEye = glm::normalize(eye - p);
    Ray ray;
    ray.st = fr.plane.stOrigin + glm::dvec2((p.x + 1) / 2, (1 - p.z) / 2) * fr.plane.stSpan;
    ray.shifted = {uv[4 * k], uv[4 * k + 1]};
    ray.V = {toEye.x, -toEye.z, toEye.y};
    // n = round(max + (min − max)·V.z), at least 1
    ray.layers = std::max(1, int(std::lround(maxLayers + (minLayers - maxLayers) * std::clamp(std::max(ray.V.z, 1e-3), 0.0, 1.0))));
    ray.exact = exactHit(fr.f, fr.plane, fr.s, eye, p);
    fr.rays.push_back(ray);
  }
  EXPECT_GT(fr.rays.size(), kMinWallPixels * w * h / (320 * 240)) << "the wall should cover much of the frame";
  return fr;
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

// The goal: at the default layer count (8 head-on to 16 at grazing), occlusion mode's shifted uv
// lies within one texel of the exact intersection on 99 % of the covered pixels, at a 45° view.
TEST(ParallaxAccuracy, OcclusionWithinOneTexelOn99PercentAt45Degrees) {
  const UvError e = uvError(with(kWall45, {"mode=occlusion"}));
  RecordProperty("share_below_1_texel", std::to_string(e.shareBelow(1)));
  RecordProperty("p99_texels", std::to_string(e.quantile(0.99)));
  EXPECT_GE(e.shareBelow(1), 0.99) << "p99 " << e.quantile(0.99) << " texels";
}

// The same measurement can fail: mode none does not shift at all, and at 45° the exact hit lies up to the
// relief's width away (0.05 units · 1 st/unit · 256 texels: up to 12.8 texels); Kaneko's offset at one
// lookup is off by texels wherever the depth changes along the ray.
TEST(ParallaxAccuracy, UnshiftedAndSingleLookupModesAreTexelsOff) {
  const UvError none = uvError(with(kWall45, {"mode=none"}));
  EXPECT_LT(none.shareBelow(1), 0.5);
  EXPECT_GT(none.quantile(0.99), 5.0);
  const UvError parallax = uvError(with(kWall45, {"mode=parallax"}));
  EXPECT_GT(parallax.quantile(0.99), 1.0);
}

// With many layers the march and the reference agree closely: relief mode's bisection leaves 1/64 of a
// layer, at 256 layers and 45° 12.8/256/64 texels; the float32 st and llvmpipe's 8-bit filter weights
// (1/256 texel) add a few hundredths. 0.25 texel on 99 % allows for the pixels where the ray grazes a stone's
// edge, where a hit a hair off the edge lands on the other side of it.
TEST(ParallaxAccuracy, ManyLayersReliefMatchesTheExactIntersection) {
  const UvError e = uvError(with(kWall45, {"mode=relief", "min_layers=256", "max_layers=256"}));
  RecordProperty("p99_texels", std::to_string(e.quantile(0.99)));
  EXPECT_LT(e.quantile(0.99), 0.25);
  EXPECT_LT(e.quantile(0.5), 0.05);
}

// height_scale < 0 turns the relief over (white lowest, black on top); the march follows the inverted
// depth, and the reference meets s·h with s < 0: the goal holds there too.
TEST(ParallaxAccuracy, NegativeHeightScaleMarchesTheInvertedRelief) {
  const UvError e = uvError(with(kWall45, {"mode=occlusion", "height_scale=-0.05"}));
  EXPECT_GE(e.shareBelow(1), 0.99) << "p99 " << e.quantile(0.99) << " texels";
}

// Kaneko's parallax is one lookup: st − P·d(st), P = stPerUnit·|s|·V.xy/V.z; Welsh's offset limiting the same
// without the /V.z. Against that formula in double, at the CPU's bilinear d of the read-back map: what bounds
// 0.1 texel on 99 %: llvmpipe's 8-bit filter weights (1/256 of a texel step in d) times |P|, 12.8 texels at
// 45° and up to 18 at the frame's edge, ~0.05 at the map's steepest texel steps; the 1 % are the stones'
// edges, where d jumps within a texel (measured p99: parallax 0.053, offset_limited 0.031; the other
// formula's shift is off by |P|·(1 − V.z)·d, texels).
TEST(ParallaxAccuracy, KanekoModesFollowTheirFormulas) {
  for (const bool divide : {true, false}) {
    const char* mode = divide ? "mode=parallax" : "mode=offset_limited";
    SCOPED_TRACE(mode);
    const Rays fr = rays(with(kWall45, {mode}));
    UvError err;  // its quantile: NaN wins
    for (const Ray& r : fr.rays)
      err.texels.push_back(glm::length((r.shifted - (r.st - fr.perRelief(r.V, divide) * fr.depth(r.st))) * fr.texels));
    const double p99 = err.quantile(0.99);
    std::printf("%s: p99 %.3g texels from the formula over %zu pixels\n", mode, p99, err.texels.size());
    EXPECT_LT(p99, 0.1);
  }
}

// Steep parallax stops at the first layer on or below the surface: within one layer, |P|/n of st, of the exact
// hit (n from the view's cosine: 16 at grazing, 8 head-on). What bounds |P|/n + 0.05 texel on 99 %: that
// layer, and the filter's weights as above; the 1 % are rays that graze a stone's edge, where the layer
// below lies on its far side (measured: 99.78 % within).
TEST(ParallaxAccuracy, SteepIsWithinOneLayerOfTheExactIntersection) {
  const Rays fr = rays(with(kWall45, {"mode=steep"}));
  size_t within = 0;
  for (const Ray& r : fr.rays)
    within += glm::length((r.shifted - r.exact.st) * fr.texels) <= glm::length(fr.perRelief(r.V) * fr.texels) / r.layers + 0.05;
  std::printf("steep: %.2f %% within one layer of the exact hit over %zu pixels\n", 100.0 * within / fr.rays.size(), fr.rays.size());
  EXPECT_GE(double(within), 0.99 * fr.rays.size());
}

// Relief mode halves the last layer 6 times: at the default layers (10 at 45°, a layer 1.28 texels) it
// leaves 1/64 of a layer, 0.02 texel, of the exact hit. What bounds 0.1 texel on 95 %: that, and the
// filter's weights; the 5 % graze stones' edges (measured: p95 0.033, p50 0.0087; stopping at either end of
// the last layer instead is off by up to 1.28).
TEST(ParallaxAccuracy, ReliefAtTheDefaultLayersIsWithinHundredthsOfATexel) {
  const UvError e = uvError(with(kWall45, {"mode=relief"}));
  std::printf("relief: p50 %.3g, p95 %.3g texels\n", e.quantile(0.5), e.quantile(0.95));
  EXPECT_LT(e.quantile(0.95), 0.1);
  EXPECT_LT(e.quantile(0.5), 0.03);
}

// height_scale = 0: every mode draws exactly what mode none (normal mapping) draws, to the bit, self-shadowing
// included, on both surfaces (the march's st − P·t with P = 0 is st itself).
TEST(ParallaxExtremes, HeightScaleZeroIsNormalMappingBitForBit) {
  for (const std::string surface : {"wall", "terrain"}) {
    const std::vector<std::string> base = {"surface=" + surface, "height_scale=0", "self_shadow=1", "cam_pitch=40"};
    const Render none = renderStep("10.6", with(base, {"mode=none"}));
    size_t covered = 0;
    for (size_t k = 0; k < none.pixels(); ++k) covered += none.covered(k);
    ASSERT_GT(covered, none.pixels() / 4) << surface;
    for (const std::string& mode : kModes) {
      SCOPED_TRACE(surface + " " + mode);
      const Render r = renderStep("10.6", with(base, {"mode=" + mode}));
      ASSERT_EQ(r.color.size(), none.color.size());
      EXPECT_EQ(std::memcmp(r.color.data(), none.color.data(), r.color.size() * sizeof(float)), 0);
      EXPECT_EQ(std::memcmp(r.aovs.at("uv").data(), none.aovs.at("uv").data(), r.color.size() * sizeof(float)), 0);
    }
  }
}

// No NaN or inf at any parameter's end, nor at the extremes the march must survive: a grazing view
// (V.z → 0), the relief at ±1 unit, one layer and 256, every mode, self-shadowing on.
TEST(ParallaxExtremes, FiniteAtEveryParameterEndAndEveryExtreme) {
  expectFiniteEverywhere("10.6", rangeEnds("10.6"));
  std::vector<std::vector<std::string>> cases;
  for (const std::string& mode : kModes)
    for (const std::vector<std::string>& c : std::vector<std::vector<std::string>>{
             {"cam_yaw=89.9", "cam_pitch=0"},
             {"surface=terrain", "cam_pitch=0.05", "height_scale=1"},
             {"height_scale=-1", "cam_pitch=10"},
             {"min_layers=1", "max_layers=1", "height_scale=0.5"},
             {"min_layers=256", "max_layers=256", "cam_yaw=80"}})
      cases.push_back(with(c, {"mode=" + mode, "self_shadow=1"}));
  expectFiniteEverywhere("10.6", cases);
}

// The march reads what its layers say: steep and occlusion at most 1 + n lookups (the entry and one per
// layer), relief 6 more for its halvings, parallax and offset_limited one, none none; head-on (V.z = 1) the
// layer count is min_layers.
TEST(ParallaxCost, LookupsStayWithinTheLayers) {
  const std::map<std::string, double> most = {{"none", 0}, {"parallax", 1}, {"offset_limited", 1},
                                              {"steep", 9}, {"occlusion", 9}, {"relief", 15}};
  for (const auto& [mode, bound] : most) {
    SCOPED_TRACE(mode);
    const Render r = renderStep("10.6", {"mode=" + mode, "min_layers=8", "max_layers=8", "cam_yaw=30"});
    const Measured m = r.counters();
    ASSERT_GT(m.events("fragments"), 1000u);
    EXPECT_LE(m.max("max_lookups"), bound);
    if (bound > 0) {
      EXPECT_GE(m.max("max_lookups"), 1);
    }
  }
}

// The layer count follows the view's cosine, n = round(max_layers + (min_layers − max_layers)·V.z): seen
// nearly head-on with 4 to 64 layers every pixel's n is small (V.z ≥ 0.9 in the frame), and no march reads
// more than its entry and one lookup a layer, 1 + the largest n on the CPU.
TEST(ParallaxCost, LayersFollowTheViewCosine) {
  const std::vector<std::string> sets = {"mode=steep", "min_layers=4", "max_layers=64", "cam_yaw=0", "cam_pitch=0"};
  const Rays fr = rays(sets);
  int most = 0;
  for (const Ray& r : fr.rays) most = std::max(most, r.layers);
  const Measured m = renderStep("10.6", sets).counters();
  std::printf("head-on: at most %d layers, %g lookups\n", most, m.max("max_lookups"));
  ASSERT_GT(m.events("fragments"), 1000u);
  EXPECT_LE(most, 12);
  EXPECT_LE(m.max("max_lookups"), 1 + most);
  EXPECT_GE(m.max("max_lookups"), 2);
}

// Self-shadowing takes only the light's diffuse and specular terms (both >= 0) where the relief blocks the
// light, so it can only darken a pixel, never move the relief; with the light low over the wall (from +x)
// the stones shadow the mortar to their left.
TEST(ParallaxShadows, SelfShadowingOnlyDarkensAndDarkensSomewhere) {
  const std::vector<std::string> base = {"cam_yaw=20", "light_pos=8,0.5,1", "height_scale=0.08"};
  const Render lit = renderStep("10.6", with(base, {"self_shadow=false"}));
  const Render shadowed = renderStep("10.6", with(base, {"self_shadow=true"}));
  EXPECT_EQ(std::memcmp(lit.aovs.at("uv").data(), shadowed.aovs.at("uv").data(), lit.color.size() * sizeof(float)), 0);
  size_t darker = 0, covered = 0;
  for (size_t k = 0; k < lit.pixels(); ++k) {
    if (!lit.covered(k)) continue;
    ++covered;
    bool anyDarker = false;
    for (int c = 0; c < 3; ++c) {
      EXPECT_LE(shadowed.color[4 * k + c], lit.color[4 * k + c]) << "pixel " << k;
      anyDarker = anyDarker || shadowed.color[4 * k + c] < lit.color[4 * k + c];
    }
    darker += anyDarker;
  }
  ASSERT_GT(covered, lit.pixels() / 4);
  EXPECT_GT(darker, covered / 20) << "the low light should leave at least 5 % of the wall in the stones' shadows";
}
