// Step 10.4: the shimmer of each mip mode on a short sequence against the 8×8 supersampled reference, Toksvig's
// factor read back from the shader against its closed form, the split screen as two renders of one path, the
// panel's in-frame measurement, the mip chain's bytes, and no NaN for any mode, degree or shininess.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "common/measure/shimmer.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;
namespace fs = std::filesystem;

namespace {

fs::path testDir() {
  const fs::path d = tmpRoot() / "mipmapping" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

ParamSet params(const std::vector<std::string>& sets) { return prepare("10.4", sets).params; }

// A flat 16-bit normal map, every texel (32768, 32768, 65535): 2c − 1 = (1.5e-5, 1.5e-5, 1), whose length is 1 in
// float32 at every mip level (all texels alike), as TextureOptions::unitNormals keeps it.
std::string flatMap(const fs::path& dir) {
  const std::string path = (dir / "flat16.png").string();
  std::vector<std::uint16_t> texels;
  for (int k = 0; k < 16; ++k) texels.insert(texels.end(), {32768, 32768, 65535});
  writePng16(path, 4, 4, 3, texels);
  return path;
}

// A 16-bit checker of two unit normals n1, n2, texel by texel, 256×256: every mip level from 1 on is (n1 + n2)/2
// at every texel, of length |n1 + n2|/2. Returns that length, from the file's texels made unit as on load.
double checkerMap(const std::string& path) {
  const glm::dvec3 n[2] = {glm::normalize(glm::dvec3(0.5, 0.1, 1)), glm::normalize(glm::dvec3(-0.3, -0.4, 1))};
  const int side = 256;
  std::vector<std::uint16_t> texels;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      for (int c = 0; c < 3; ++c) texels.push_back(std::uint16_t(std::lround((n[(x + y) % 2][c] + 1) / 2 * 65535)));
  writePng16(path, side, side, 3, texels);
  glm::dvec3 stored[2];
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 3; ++c) stored[k][c] = 2 * texels[3 * k + c] / 65535.0 - 1;
  return glm::length(glm::normalize(stored[0]) + glm::normalize(stored[1])) / 2;
}

}  // namespace

// The lecture's claim and its sequel, measured on 8 frames at 160×90 (the order assertions). Measured
// at the defaults on llvmpipe: flicker none 3.7× the reference's, trilinear 0.1×; bias trilinear +5.4 %,
// toksvig +1.7 %; PSNR trilinear 23.9 dB, toksvig 28.3 dB. The bounds keep a factor of ~2 of margin.
TEST(Mipmapping, NoneShimmersTrilinearIsTooBrightToksvigFixesMostOfIt) {
  const SequenceSpec spec{160, 90, 8, 1.0 / 30, 8};
  const auto rows = shimmerSweep(headlessColor("10.4"), params({"shininess=64"}), {"split=1"}, "mip",
                                 {"none", "trilinear", "toksvig"}, {"mip=none"}, spec);
  const SequenceError none = rows[0].error, tri = rows[1].error, toks = rows[2].error;
  for (const auto& r : rows)
    std::printf("%-10s flicker %.2fx  PSNR %.2f dB  bias %+.2f %%\n", r.value.c_str(), r.error.flickerRatio(),
                r.error.psnrMean, r.error.biasPercent);
  EXPECT_GT(none.flickerRatio(), 2.0) << "without mips the sequence flickers well above the reference";
  EXPECT_GT(none.flicker, 5 * tri.flicker);
  EXPECT_LT(tri.flickerRatio(), 1.0) << "trilinear does not flicker more than the reference";
  EXPECT_GT(tri.biasPercent, 2.0) << "mipmapped normals: the distant highlight too bright";
  EXPECT_LT(std::abs(toks.biasPercent), 0.5 * tri.biasPercent) << "Toksvig removes most of the bias";
  EXPECT_GE(toks.psnrMean, tri.psnrMean + 3.0);
}

// On the checker (plane and moon), which every pixel reads at level 3 or more (the plane's nearest pixel
// spans 12 texels of the 1024 a unit, the moon's 8 of 256 around its 50-unit girth): the shader's |Na|
// (view=normal_length) is |n1 + n2|/2; its factor (view=toksvig_factor) is ft = |Na| / (|Na| + s (1 − |Na|)),
// s = 3·shininess, of that |Na| in double; the shaded pixel is adsColor with the exponent s' = max(ft·s, 1) and
// the specular scaled by (1 + s')/(1 + s), from the normal and eye position AOVs, the light at light_pos and the
// silver material. What bounds 1e-4 on |Na|: the texels' 16-bit rounding on load and in each mip average
// (measured: 2.0e-5); on ft, that times dft/d|Na| = s / (|Na| + s (1 − |Na|))², 2.1 at s = 3 (measured: 4.3e-5
// at s = 3); 1e-4 on the colour: float32 pow at exponents up to 3000 on cos φ rounded to 6e-8 (measured:
// 1.7e-5). On a flat map, |Na| and ft are 1 exactly at every pixel.
TEST(Mipmapping, NormalLengthFactorAndShadeAreToksvigsClosedForms) {
  const fs::path dir = testDir();
  const std::string checker = (dir / "checker16.png").string(), flat = flatMap(dir);
  const double na = checkerMap(checker);
  const double ma = 0.1923, md = 0.5075, ms = 0.5083;  // the textbook's silver
  for (const char* shininess : {"1", "64", "1000"}) {
    SCOPED_TRACE(shininess);
    const std::vector<std::string> base = {"split=1", "mip=toksvig", std::string("shininess=") + shininess};
    auto with = [&](const std::string& map, const std::string& view) {
      std::vector<std::string> sets = base;
      sets.insert(sets.end(), {"normal_map=" + map, "moon_map=" + map, "view=" + view});
      return renderStep("10.4", sets, 128, 72);
    };
    const double s = 3 * std::stod(shininess), ft = na / (na + s * (1 - na)), sCorrected = std::max(ft * s, 1.0);
    const Render length = with(checker, "normal_length"), factor = with(checker, "toksvig_factor"),
                 shaded = with(checker, "shaded");
    const ParamSet p = params(base);
    const glm::dmat4 view(orbitCamera(p, 128.0f / 72).view);
    const auto lp = p.v3("light_pos");
    const glm::dvec3 light(view * glm::dvec4(lp[0], lp[1], lp[2], 1));
    const double g = p.f("global_ambient");
    size_t covered = 0;
    double worstLength = 0, worstFactor = 0, worstColour = 0;
    for (size_t k = 0; k < length.pixels(); ++k) {
      if (!length.covered(k)) continue;
      const glm::dvec3 n = shaded.at("normal", k), pos = shaded.at("eyepos", k);
      const glm::dvec3 L = glm::normalize(light - pos), H = glm::normalize(L + glm::normalize(-pos));
      const double want = g * ma + md * std::max(glm::dot(L, n), 0.0) +
                          (1 + sCorrected) / (1 + s) * ms * std::pow(std::max(glm::dot(H, n), 0.0), sCorrected);
      worstLength = nanMax(worstLength, std::abs(length.color[4 * k] - na));
      worstFactor = nanMax(worstFactor, std::abs(factor.color[4 * k] - ft));
      for (int c = 0; c < 3; ++c) worstColour = nanMax(worstColour, std::abs(shaded.color[4 * k + c] - want));
      ++covered;
    }
    std::printf("|Na| %.4f: %zu pixels, |Na| off by %.2e, ft by %.2e, colour by %.2e\n", na, covered, worstLength,
                worstFactor, worstColour);
    ASSERT_GT(covered, length.pixels() / 2);  // measured: 76 % of the frame
    EXPECT_LT(worstLength, 1e-4);
    EXPECT_LT(worstFactor, 1e-4 * s / std::pow(na + s * (1 - na), 2));
    EXPECT_LT(worstColour, 1e-4);

    const Render flatLength = with(flat, "normal_length"), flatFactor = with(flat, "toksvig_factor");
    size_t flatCovered = 0;
    for (size_t k = 0; k < flatLength.pixels(); ++k)
      if (flatLength.covered(k)) {
        ++flatCovered;
        ASSERT_EQ(flatLength.color[4 * k], 1.0f) << "pixel " << k;
        ASSERT_EQ(flatFactor.color[4 * k], 1.0f) << "pixel " << k;
      }
    EXPECT_EQ(flatCovered, covered) << "the flat map covers what the checker does";
  }
}

// The split screen is two draws of the one scene through scissors: left of the divider the `mip` render,
// right of it the `mip_right` render, pixel for pixel; the divider is 2 px wide.
TEST(Mipmapping, SplitScreenIsTheTwoModesSideBySide) {
  const int w = 120, h = 68, divider = 48;  // split 0.4
  const Render split = renderStep("10.4", {"mip=none", "mip_right=toksvig", "split=0.4"}, w, h);
  const Render left = renderStep("10.4", {"mip=none", "split=1"}, w, h);
  const Render right = renderStep("10.4", {"mip=toksvig", "split=1"}, w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t k = size_t(y) * w + x;
      const Render& want = x < divider ? left : right;
      if (x == divider - 1 || x == divider) {
        ASSERT_EQ(split.color[4 * k], 1.0f) << "divider at x " << x;
        continue;
      }
      for (int c = 0; c < 3; ++c) ASSERT_EQ(split.color[4 * k + c], want.color[4 * k + c]) << x << "," << y;
    }
}

// measure=1 renders every mode and the reference inside the frame; the frame itself must come out as without
// it, and the notes carry a line per mode.
TEST(Mipmapping, PanelMeasurementLeavesTheFrameAlone) {
  PreparedStep s = prepare("10.4", {"measure=1"});
  Headless& headless = Headless::get();
  gl::Framebuffer fb(96, 54, gl::ColorFormat::Float);
  const FrameStats stats = headless.draw(*s.step, s.params, fb, Measure::Now);
  const auto measured = fb.readColorFloat();
  const Render plain = renderStep("10.4", {"measure=0"}, 96, 54);
  EXPECT_EQ(measured, plain.color);
  const Measured counted = stats.measured.value().counters;
  EXPECT_EQ(counted.events("fragments"), plain.counters().events("fragments"))
      << "the nested passes count into their own buffer";
  const auto notes = s.step->notes(s.params, counted);
  for (const auto& n : notes) std::printf("%-30s %s\n", n.label.c_str(), n.text.c_str());
  for (const char* mode : {"none", "nearest", "trilinear", "anisotropic", "toksvig"})
    EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [&](const Note& n) { return n.label == mode; })) << mode;
}

// The mip chain costs a third more: 1 + 1/4 + 1/16 + ... of each map's texels. Each mode is rendered twice:
// a frame's texture bytes also count what the frame before it used (the cache frees it a frame later).
TEST(Mipmapping, MipChainAddsAThird) {
  auto rendered = [](const char* mip) {
    renderStep("10.4", {mip, "split=1"}, 32, 18);
    return renderStep("10.4", {mip, "split=1"}, 32, 18);
  };
  const Render none = rendered("mip=none"), tri = rendered("mip=trilinear");
  const double ratio = double(tri.stats.textureBytes) / double(none.stats.textureBytes);
  EXPECT_NEAR(ratio, 4.0 / 3.0, 1e-3);
}

// Every mode, the anisotropy's ends, shininess over its range, every view, the divider at both ends.
TEST(Mipmapping, NoNaNForAnyModeDegreeOrShininess) {
  for (const char* mip : {"none", "nearest", "trilinear", "anisotropic", "toksvig"})
    for (const char* aniso : {"1", "16"})
      for (const char* shininess : {"1", "64", "1000"}) {
        const Render r = renderStep("10.4", {std::string("mip=") + mip, std::string("aniso=") + aniso,
                                             std::string("shininess=") + shininess, "split=1"}, 64, 36);
        EXPECT_TRUE(allFinite(r.color)) << mip << " aniso " << aniso << " shininess " << shininess;
        for (const auto& [name, data] : r.aovs) EXPECT_TRUE(allFinite(data)) << mip << " " << name;
      }
  for (const char* view : {"mip_level", "normal_length", "toksvig_factor"})
    for (const char* split : {"0", "1"}) {
      const Render r = renderStep("10.4", {std::string("view=") + view, std::string("split=") + split}, 64, 36);
      EXPECT_TRUE(allFinite(r.color)) << view;
    }
}

// A frame that throws halfway (a bad map in the split-screen's first half) leaves no GL state behind: the
// scissor of the split once stayed on and clipped every later render of the process to its corner.
TEST(Mipmapping, AFailedFrameLeavesNoScissorBehind) {
  const std::string grey = tmpRoot().string() + "/mip_grey_" + std::to_string(getpid()) + ".png";
  writePng(grey, 8, 8, 1, std::vector<unsigned char>(64, 100));
  EXPECT_THROW(renderStep("10.4", {"normal_map=" + grey, "split=0.5"}, 32, 24), InputError);
  const Render r = renderStep("10.1", {}, 160, 120);
  size_t covered = 0;
  for (size_t k = 0; k < r.pixels(); ++k) covered += r.covered(k);
  EXPECT_GT(covered, r.pixels() / 10);
}
