// Step 10.6 against references computed on the CPU: the exact first intersection of each pixel's view ray with
// the bilinear height field, in double (chapters/10_surface_detail/parallax_plane.h), the march's bounds on
// its own lookups, and normal mapping itself at height_scale = 0.
#include <gtest/gtest.h>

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

UvError uvError(std::vector<std::string> sets, int w = 320, int h = 240) {
  PreparedStep s = prepare("10.6", sets);
  return measureUvError(*s.step, s.params, w, h);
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
  ASSERT_GT(e.texels.size(), 30000u) << "the wall should cover much of the 320x240 frame";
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
  ASSERT_GT(e.texels.size(), 30000u);
  EXPECT_GE(e.shareBelow(1), 0.99) << "p99 " << e.quantile(0.99) << " texels";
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
