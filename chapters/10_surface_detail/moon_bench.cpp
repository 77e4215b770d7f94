// `cglab bench 10.3`: the moon's three modes at 1280x720, ms per frame and texture bytes with and without
// mip chains; the prec sweep behind the default (silhouette error against cost); and the two normal maps,
// Stellarium's and the one derived at the Moon's real relief, by how far they tilt the normal.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "common/commands/headless.h"
#include "common/assets/assets.h"
#include "common/image/normalmap.h"
#include "common/bench/bench.h"
#include "common/measure/silhouette.h"

namespace cglab {
namespace {

using namespace bench;

// Configurations alternate in rounds, so that load from other processes falls on all of them alike.
constexpr int kRounds = 5, kFramesPerRound = 6;

void modeRows() {
  std::printf("\n== 10.3 the three modes at %dx%d, default view (prec 64, moon_color 4096x2048, moon_normals "
              "1024x512): %d rounds of %d frames, each after %d warm-up ==\n", kWidth, kHeight, kRounds,
              kFramesPerRound, kWarmup);
  std::printf("%-11s %-8s %9s %9s %10s %9s %11s %13s\n", "mode", "mipmaps", "wall ms", "wall p90", "pipelined",
              "vertices", "vtx+idx B", "texture B");
  Headless::get();  // the context
  gl::Framebuffer fb(kWidth, kHeight);
  struct Config {
    PreparedStep step;
    std::unique_ptr<Renderer> renderer;  // its own caches: every configuration keeps its textures resident
    Timing timing;
    FrameStats stats;
  };
  std::vector<Config> configs;
  for (const bool mips : {true, false})
    for (const char* mode : {"texture", "normal_map", "both"})
      configs.push_back({prepare("10.3", {std::string("mode=") + mode, mips ? "mipmaps=true" : "mipmaps=false"}),
                         std::make_unique<Renderer>(), {}, {}});
  for (int r = 0; r < kRounds; ++r)
    for (Config& c : configs) {
      auto frame = [&] { c.stats = c.renderer->drawFrame(*c.step.step, c.step.params, fb); };
      timeFinished(kFramesPerRound, c.timing, frame);
      timePipelined(kFramesPerRound, c.timing, frame);
    }
  nlohmann::json series = nlohmann::json::array();
  for (const Config& c : configs) {
    const std::string mode = c.step.params.choice("mode");
    const bool mips = c.step.params.b("mipmaps");
    const Timing& t = c.timing;
    std::printf("%-11s %-8s %9.2f %9.2f %10.2f %9zu %11zu %13zu\n", mode.c_str(), mips ? "on" : "off", t.wall(),
                t.wall(0.9), t.pipelined(), c.stats.vertices, c.stats.bufferBytes, c.stats.textureBytes);
    series.push_back({{"mode", mode}, {"mipmaps", mips}, {"ms", t.wall()}, {"pipelined_ms", t.pipelined()},
                      {"texture_bytes", c.stats.textureBytes}, {"buffer_bytes", c.stats.bufferBytes}});
  }
  record("10.3_modes", series);
  std::printf("texture B: RGBA8 on the GPU, the mip chain adding a third; mode texture builds no tangents\n");
}

void precRows() {
  const PreparedStep defaults = prepare("10.3", {});
  const double d = defaults.params.f("cam_distance");
  const std::vector<int> precs = {16, 24, 32, 48, 56, 64, 72, 96, 128, 256};
  std::printf("\n== 10.3 sphere prec: silhouette error (bound from the deepest facet, camera distance %.1f) and ms "
              "per frame at %dx%d, mode both (%d rounds of %d frames) ==\n", d, kWidth, kHeight, kRounds,
              kFramesPerRound);
  std::printf("%6s %9s %12s %12s %12s %9s\n", "prec", "vertices", "facet gap/r", "px at 720", "px at 480", "wall ms");
  Headless& hl = Headless::get();
  gl::Framebuffer fb(kWidth, kHeight);
  std::vector<Timing> timings(precs.size());
  std::vector<size_t> vertices(precs.size());
  for (int r = 0; r < kRounds; ++r)
    for (size_t k = 0; k < precs.size(); ++k) {  // one renderer: the textures stay, the warm-up builds the mesh
      PreparedStep s = prepare("10.3", {"prec=" + std::to_string(precs[k])});
      timeFinished(kFramesPerRound, timings[k], [&] { vertices[k] = hl.draw(*s.step, s.params, fb).vertices; });
    }
  nlohmann::json series = nlohmann::json::array();
  for (size_t k = 0; k < precs.size(); ++k) {
    const int prec = precs[k];
    const double at720 = sphereSilhouetteErrorPx(prec, d, 720, 45), at480 = sphereSilhouetteErrorPx(prec, d, 480, 45);
    std::printf("%6d %9zu %12.3e %12.3f %12.3f %9.2f%s\n", prec, vertices[k], sphereFacetGap(prec), at720, at480,
                timings[k].wall(), prec == defaults.params.i("prec") ? "  <- default" : "");
    series.push_back({{"prec", prec}, {"gap", sphereFacetGap(prec)}, {"px_720", at720}, {"px_480", at480},
                      {"ms", timings[k].wall()}});
  }
  record("10.3_prec", series);
  std::printf("default: the smallest prec in steps of 8 under 0.5 px at 720 px tall (window and bench)\n");
}

struct Tilt {
  double mean = 0, median = 0, p99 = 0, max = 0;
};
// Angles between each texel's normal and the flat (0,0,1), in degrees.
Tilt tilt(const std::string& asset) {
  const Asset* a = findAsset(asset);
  const Image img = readImage(resolveInput("normal_map", asset));
  std::vector<double> deg;
  for (const glm::vec3& n : decodeNormalMap(img, a && a->convention == "dx" ? NormalConvention::DirectX
                                                                            : NormalConvention::OpenGL))
    deg.push_back(glm::degrees(std::atan2(std::hypot(n.x, n.y), double(n.z))));
  Tilt t;
  for (double x : deg) t.mean += x / double(deg.size()), t.max = std::max(t.max, x);
  t.median = quantile(deg, 0.5), t.p99 = quantile(deg, 0.99);
  return t;
}

void normalMapRows() {
  std::printf("\n== 10.3 the two moon normal maps: tilt from the flat normal per texel (1024x512 each) ==\n");
  std::printf("%-24s %9s %9s %9s %9s\n", "normal_map", "mean °", "median °", "p99 °", "max °");
  const Tilt stellarium = tilt("moon_normals"), derived = tilt("lunar_normals_derived");
  for (const auto& [name, t] : {std::pair{"moon_normals", stellarium}, std::pair{"lunar_normals_derived", derived}})
    std::printf("%-24s %9.2f %9.2f %9.2f %9.2f\n", name, t.mean, t.median, t.p99, t.max);
  // small tilts grow with the relief's scale: tan(tilt) ∝ scale
  const double ratio = std::tan(glm::radians(stellarium.median)) / std::tan(glm::radians(derived.median));
  std::printf("Stellarium's median slope is %.1fx the real relief's (lunar_normals_derived: scale %s from ±10 km); "
              "8-bit rounding alone tilts a flat normal 0.32°\n", ratio,
              readMetadata(resolveInput("normal_map", "lunar_normals_derived")).at("cglab.normalmap.scale").c_str());
  record("10.3_normal_maps", {{"moon_normals_median_deg", stellarium.median},
                              {"lunar_normals_derived_median_deg", derived.median}, {"slope_ratio", ratio}});
}

void benchMoon(double) {
  resolveInput("normal_map", "lunar_normals_derived");  // made now if missing, not inside a table
  modeRows();
  precRows();
  normalMapRows();
}

}  // namespace

CGLAB_BENCH("10.3", benchMoon);

}  // namespace cglab
