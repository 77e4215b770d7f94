// `cglab bench 10.4`: the shimmer of each `mip` mode against an 8×8 supersampled reference (flicker, PSNR,
// luminance bias), what each costs (ms per frame, texture bytes), how the bias moves with shininess and with
// the light's height, and why Toksvig needs unit normals at 16 bits.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "common/commands/headless.h"
#include "common/assets/assets.h"
#include "common/bench/bench.h"
#include "common/measure/shimmer.h"

namespace cglab {
namespace {

using namespace bench;

// The step's own choices of `mip`.
std::vector<std::string> mipModes() { return ParamSet(makeStep("10.4")->params()).decl("mip").choices; }
const std::vector<std::string> kCommon = {"split=1", "measure=0", "view=shaded"};

// The step through the framework's renderer, with the comparisons' common settings.
struct Harness {
  Headless& h = Headless::get();
  std::unique_ptr<Step> step = makeStep("10.4");
  RenderColor render = headlessColor("10.4");
  ParamSet params(const std::vector<std::string>& sets = {}) {
    ParamSet p(step->params());
    for (const auto& a : kCommon) p.set(a);
    for (const auto& a : sets) p.set(a);
    return p;
  }
};

SequenceError errorOf(const std::vector<SweepRow>& rows, const std::string& mode) {
  for (const auto& r : rows)
    if (r.value == mode) return r.error;
  return {};
}

// The map's level-0 texels as the file stores them: |2c − 1| and the Toksvig factor that length alone would
// give at exponent s, i.e. what an 8-bit map does to Toksvig where nothing is averaged.
void eightBitLengths(const std::string& asset, double s) {
  const Image img = readImage(resolveInput("normal_map", asset));
  double sum = 0, lo = 2, hi = 0, ftSum = 0, ftMin = 1;
  const size_t n = size_t(img.width) * img.height;
  for (size_t k = 0; k < n; ++k) {
    const float* c = &img.pixels[k * img.channels];
    const double len = std::sqrt(std::pow(2.0 * c[0] - 1, 2) + std::pow(2.0 * c[1] - 1, 2) + std::pow(2.0 * c[2] - 1, 2));
    const double na = std::min(len, 1.0), ft = na / (na + s * (1 - na));
    sum += len, lo = std::min(lo, len), hi = std::max(hi, len), ftSum += ft, ftMin = std::min(ftMin, ft);
  }
  std::printf("%s, %d-bit file: |2c-1| mean %.4f, min %.4f, max %.4f -> Toksvig's ft at exponent %.0f: mean %.3f, "
              "min %.3f\n", asset.c_str(), img.bits, sum / n, lo, hi, s, ftSum / n, ftMin);
  // 16-bit unit normals: each component rounded to 1/65535 of the range [-1, 1], so |N| is off by at most
  // about sqrt(3)/65535 = 2.6e-5 and ft >= 1 / (1 + s·2.6e-5)
  std::printf("the same made unit and stored at 16 bits (TextureOptions::unitNormals): ft >= %.4f (bound)\n",
              1 / (1 + s * std::sqrt(3.0) / 65535));
}

void benchMipmapping(double) {
  Harness hs;
  const ParamSet defaults = hs.params();
  const double speed = defaults.f("speed"), tile = defaults.f("tile");

  // 1. shimmer and error of every mode, one reference
  const SequenceSpec spec{320, 180, 24, 1.0 / 30, 8};
  std::printf("\n== 10.4 shimmer at %dx%d, %d frames %.4f s apart (camera %.2f units/s, map repeat %.2f units), "
              "default parameters ==\n", spec.w, spec.h, spec.frames, spec.dt, speed, tile);
  std::printf("reference: mip=none at %dx%d (%dx%d samples a pixel), each sample clamped to [0,1], box-filtered\n",
              spec.w * spec.supersample, spec.h * spec.supersample, spec.supersample, spec.supersample);
  auto t0 = Clock::now();
  const auto rows = shimmerSweep(hs.render, defaults, {}, "mip", mipModes(), {"mip=none"}, spec);
  std::printf("%-12s %9s %8s %9s %8s %8s\n", "mip", "flicker", "x ref", "PSNR dB", "min dB", "bias %");
  nlohmann::json series = nlohmann::json::array();
  for (const auto& r : rows) {
    std::printf("%-12s %9.4f %8.2f %9.2f %8.2f %+8.2f\n", r.value.c_str(), r.error.flicker, r.error.flickerRatio(),
                r.error.psnrMean, r.error.psnrMin, r.error.biasPercent);
    series.push_back({{"mip", r.value}, {"flicker_ratio", r.error.flickerRatio()}, {"psnr_db", r.error.psnrMean},
                      {"bias_percent", r.error.biasPercent}});
  }
  record("10.4_mip_bias", series);
  std::printf("%-12s %9.4f %8.2f\n", "reference", rows[0].error.referenceFlicker, 1.0);
  std::printf("flicker: mean |Y_t - Y_t-1| over pixels and frame pairs (Rec. 709 Y of the displayed frame); "
              "PSNR: mean and\nworst over frames; bias: mean Y against the reference's (%.1f s)\n", msSince(t0) / 1000);

  // 2. cost at the issues' frame size
  constexpr int kFrames = 5;
  std::printf("\n== 10.4 cost at %dx%d, split=1: %d frames each after %d warm-up (anisotropic: aniso=%d) ==\n", kWidth,
              kHeight, kFrames, kWarmup, defaults.i("aniso"));
  std::printf("%-12s %9s %9s %10s %12s %11s %8s\n", "mip", "wall ms", "wall p90", "pipelined", "x trilinear",
              "texture B", "vs none");
  gl::Framebuffer big(kWidth, kHeight);
  std::map<std::string, std::pair<Timing, size_t>> cost;
  for (const auto& mode : mipModes()) {
    ParamSet p = hs.params({"mip=" + mode});
    FrameStats s;
    Timing t;
    auto draw = [&] { s = hs.h.draw(*hs.step, p, big); };
    timeFinished(kFrames, t, draw);
    timePipelined(kFrames, t, draw);
    cost[mode] = {t, s.textureBytes};  // after the warm-up: this mode's textures only
  }
  for (const auto& mode : mipModes()) {
    const auto& [t, bytes] = cost[mode];
    std::printf("%-12s %9.2f %9.2f %10.2f %12.2f %11zu %+7.1f%%\n", mode.c_str(), t.wall(), t.wall(0.9),
                t.pipelined(), t.wall() / cost["trilinear"].first.wall(), bytes,
                100.0 * (double(bytes) / double(cost["none"].second) - 1));
  }
  std::printf("every mode samples the same RGBA16 unit-normal maps (plane %s, moon %s); the mip chain adds 1/3\n",
              defaults.str("normal_map").c_str(), defaults.str("moon_map").c_str());

  // 3. and 4.: the bias of trilinear and what Toksvig leaves of it, per shininess and per light height; each
  // row has its own reference (the lighting changes it)
  const SequenceSpec small{160, 90, 12, 1.0 / 30, 8};
  auto sweepRow = [&](const std::string& label, const std::vector<std::string>& sets) {
    const auto r = shimmerSweep(hs.render, hs.params(sets), {}, "mip", {"trilinear", "toksvig"}, {"mip=none"}, small);
    const SequenceError tri = errorOf(r, "trilinear"), tok = errorOf(r, "toksvig");
    std::printf("%-22s %+13.2f %+11.2f %11.0f %%  %9.2f %9.2f %+8.2f\n", label.c_str(), tri.biasPercent,
                tok.biasPercent, tri.biasPercent != 0 ? 100 * (1 - tok.biasPercent / tri.biasPercent) : 0.0,
                tri.psnrMean, tok.psnrMean, tok.psnrMean - tri.psnrMean);
  };
  auto header = [&](const char* what) {
    std::printf("\n== 10.4 %s: trilinear vs toksvig at %dx%d, %d frames, own reference each ==\n", what, small.w,
                small.h, small.frames);
    std::printf("%-22s %13s %11s %13s  %9s %9s %8s\n", "", "trilinear bias", "toksvig", "bias removed", "tri dB",
                "toks dB", "gain dB");
  };
  t0 = Clock::now();
  header("bias against shininess (exponent 3x)");
  for (int s : {8, 32, 64, 128, 256}) sweepRow("shininess " + std::to_string(s), {"shininess=" + std::to_string(s)});
  header("bias against the light's height (45 units ahead; shininess 64)");
  for (int deg : {5, 15, 27, 45, 70}) {
    const double e = glm::radians(double(deg));
    char light[64];
    std::snprintf(light, sizeof light, "light_pos=0,%.2f,%.2f", 45 * std::sin(e), -45 * std::cos(e));
    sweepRow("light " + std::to_string(deg) + " deg up", {light});
  }
  std::printf("Toksvig widens the highlight; the diffuse term's own bias (the mip's average normal renormalized\n"
              "lights 1/|Na| too bright where no normal faces away from the light, too dark at grazing light where\n"
              "many do) it leaves alone (%.1f s)\n", msSince(t0) / 1000);

  // 4b. how much of Toksvig's gain depends on the reference: the same comparison against references of 2x2
  // to 16x16 samples a pixel (one that still aliases adds its own error to both modes and hides the gap)
  t0 = Clock::now();
  std::printf("\n== 10.4 Toksvig's gain against the reference's samples a pixel (%dx%d, %d frames, shininess %g) ==\n",
              small.w, small.h, small.frames, defaults.f("shininess"));
  std::printf("%-12s %9s %9s %8s %13s\n", "reference", "tri dB", "toks dB", "gain dB", "ref flicker");
  nlohmann::json convergence = nlohmann::json::array();
  for (int factor : {2, 4, 8, 16}) {
    SequenceSpec c = small;
    c.supersample = factor;
    const auto r = shimmerSweep(hs.render, defaults, {}, "mip", {"trilinear", "toksvig"}, {"mip=none"}, c);
    const SequenceError tri = errorOf(r, "trilinear"), tok = errorOf(r, "toksvig");
    std::printf("%2dx%-9d %9.2f %9.2f %+8.2f %13.4f\n", factor, factor, tri.psnrMean, tok.psnrMean,
                tok.psnrMean - tri.psnrMean, tri.referenceFlicker);
    convergence.push_back({{"supersample", factor}, {"trilinear_db", tri.psnrMean}, {"toksvig_db", tok.psnrMean},
                           {"gain_db", tok.psnrMean - tri.psnrMean}, {"trilinear_bias_percent", tri.biasPercent},
                           {"toksvig_bias_percent", tok.biasPercent}});
  }
  record("10.4_toksvig_reference", convergence);
  std::printf("(%.1f s)\n", msSince(t0) / 1000);

  // 5. why unit normals at 16 bits
  std::printf("\n== 10.4 Toksvig reads |N|: what the file's rounding alone does to it at shininess %g ==\n",
              defaults.f("shininess"));
  eightBitLengths(defaults.str("normal_map"), 3 * defaults.f("shininess"));
  eightBitLengths(defaults.str("moon_map"), 3 * defaults.f("shininess"));
}

}  // namespace

CGLAB_PLOTTED_BENCH("10.4", benchMipmapping);

}  // namespace cglab
