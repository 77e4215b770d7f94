// `cglab bench 10.6`: each mode's shifted uv against the exact ray/height-field intersection (the CPU's, in
// double: parallax_plane.h), per layer count, at a 45° view, with its cost: the height lookups per fragment
// (counted, the same on every machine) and ms per frame at 1280x720; the speed/accuracy front over lookups
// and the 99th percentile; the share of pixels whose exact hit is not over the plane (the silhouette a flat
// plane cannot draw); the default frame.
#include <cmath>
#include <cstdio>

#include "common/commands/headless.h"
#include "common/bench/bench.h"
#include "parallax_plane.h"

namespace cglab {
namespace {

using namespace bench;

struct Row {
  std::string mode, layers;
  double p50 = 0, p99 = 0, below1 = 0, outside = 0, lookups = 0, ms = 0;
  bool front = false;
};

constexpr int kFrames = 10, kErrorW = 400, kErrorH = 300;

Row measure(const std::string& mode, int minLayers, int maxLayers) {
  const std::vector<std::string> sets = {"mode=" + mode, "min_layers=" + std::to_string(minLayers),
                                         "max_layers=" + std::to_string(maxLayers), "cam_yaw=45", "cam_pitch=0",
                                         "cam_distance=2.2"};
  PreparedStep s = prepare("10.6", sets);
  const UvError e = measureUvError(Headless::get().renderer(), *s.step, s.params, kErrorW, kErrorH);
  gl::Framebuffer small(kErrorW, kErrorH);
  const Measured m = Headless::get().draw(*s.step, s.params, small, Measure::Now).measured.value().counters;
  gl::Framebuffer fb(kWidth, kHeight);
  Timing t;
  timeFinished(kFrames, t, [&] { Headless::get().draw(*s.step, s.params, fb); });
  Row r{mode, minLayers == maxLayers ? std::to_string(minLayers) : std::to_string(minLayers) + "-" + std::to_string(maxLayers)};
  r.p50 = e.quantile(0.5), r.p99 = e.quantile(0.99), r.below1 = e.shareBelow(1);
  r.outside = e.texels.empty() ? 0 : double(e.outside) / double(e.texels.size());
  r.lookups = m.mean("lookups", "fragments");
  r.ms = t.wall();
  return r;
}

void benchParallax(double) {
  const ParamSet defaults(makeStep("10.6")->params());
  const int defMin = defaults.i("min_layers"), defMax = defaults.i("max_layers");
  std::vector<Row> rows;
  for (const std::string& mode : defaults.decl("mode").choices) {
    if (mode == "steep" || mode == "occlusion" || mode == "relief") {
      for (int n : {1, 2, 4, 8, 16, 32, 64, 128}) rows.push_back(measure(mode, n, n));
      rows.push_back(measure(mode, defMin, defMax));
    } else {
      rows.push_back(measure(mode, defMin, defMax));  // no layers: one row
      rows.back().layers = "-";
    }
  }
  // the front: no other row reads as few lookups and is as accurate, and better in one of the two (lookups,
  // not ms: on a CPU shared with other work the times of neighbouring rows swap from run to run)
  for (Row& r : rows) {
    r.front = true;
    for (const Row& o : rows)
      if (o.lookups <= r.lookups && o.p99 <= r.p99 && (o.lookups < r.lookups || o.p99 < r.p99)) r.front = false;
  }
  std::printf("\n== 10.6 shifted uv against the exact intersection, stone wall, height_scale %.3g, 45° view, %dx%d; "
              "ms per frame at %dx%d (%d frames) ==\n", defaults.f("height_scale"), kErrorW, kErrorH, kWidth, kHeight, kFrames);
  std::printf("%-15s %8s %10s %10s %10s %9s %9s %6s\n", "mode", "layers", "p50 tex", "p99 tex", "< 1 tex", "lookups",
              "wall ms", "front");
  const std::string def = std::to_string(defMin) + "-" + std::to_string(defMax);
  auto isDefault = [&](const Row& r) { return r.mode == defaults.choice("mode") && r.layers == def; };
  nlohmann::json series = nlohmann::json::array();
  for (const Row& r : rows) {
    std::printf("%-15s %8s %10.3f %10.3f %9.2f%% %9.2f %9.2f %6s\n", r.mode.c_str(), r.layers.c_str(), r.p50, r.p99,
                100 * r.below1, r.lookups, r.ms, r.front ? "*" : "");
    // "occlusion 8-16", "none": the row the deck's numbers name
    const std::string configuration = r.layers == "-" ? r.mode : r.mode + " " + r.layers;
    series.push_back({{"configuration", configuration}, {"mode", r.mode}, {"layers", r.layers}, {"p50_texels", r.p50},
                      {"p99_texels", r.p99},
                      {"share_below_1_texel", r.below1}, {"lookups", r.lookups}, {"ms", r.ms}, {"front", r.front},
                      {"default", isDefault(r)}});
  }
  record("10.6_speed_accuracy", series);
  for (const Row& r : rows)
    if (isDefault(r))
      std::printf("default (%s, %s layers): %s the front\n", r.mode.c_str(), def.c_str(), r.front ? "on" : "NOT on");
  std::printf("lookups: height lookups per fragment, mean; %.2f %% of the pixels have their exact hit beyond the "
              "plane's edge: there a displaced surface shows its silhouette, the flat plane shows relief\n",
              100 * rows.front().outside);

  PreparedStep s = prepare("10.6", {});
  gl::Framebuffer fb(kWidth, kHeight);
  Timing t;
  timeFinished(3 * kFrames, t, [&] { Headless::get().draw(*s.step, s.params, fb); });
  std::printf("\n== 10.6 default frame, headless, %dx%d: median %.2f ms, 90th percentile %.2f ms ==\n", kWidth, kHeight,
              t.wall(), t.wall(0.9));
}

}  // namespace

CGLAB_PLOTTED_BENCH("10.6", benchParallax);

}  // namespace cglab
