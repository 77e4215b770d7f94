// `cglab bench 10.2`: what a normal map's encoding loses (RGB8, RGB16, two-channel RG8 against the float
// map), and each sphere tangent mode's angle error against the exact frame cross(Y, P) with its cost.
#include <cmath>
#include <cstdio>

#include "common/commands/headless.h"
#include "common/assets/assets.h"
#include "common/image/normalmap.h"
#include "common/bench/bench.h"
#include "common/measure/statistics.h"

namespace cglab {
namespace {

using namespace bench;

void encodingRows() {
  // the float map: the stone height map's normals in double, before any quantization
  const Image height = readImage(resolveInput("height", "stone_height"));
  const auto normals = heightToNormals(height, 8.0, SlopeMethod::Central, true);
  std::printf("\n== 10.2 normal-map encodings against the float map (stone_height, %dx%d, scale 8, central) ==\n",
              height.width, height.height);
  std::printf("%-22s %12s %12s %14s\n", "encoding", "mean °", "max °", "bytes/texel");
  for (const EncodingError& e : measureEncodingErrors(normals))
    std::printf("%-22s %12.4f %12.4f %14zu\n", e.name.c_str(), e.meanDeg, e.maxDeg, e.bytesPerTexel);
}

struct ModeError {
  double mean = 0, max = 0, capMean = 0, capMax = 0;
};

// Tangent AOV against the exact camera-space tangent, over covered pixels, the polar caps apart.
ModeError modeError(const std::string& mode, int w, int h) {
  PreparedStep s = prepare("10.2", {"tangents=" + mode, "cam_pitch=60"});
  Headless& hl = Headless::get();
  gl::Framebuffer fb(w, h);
  const auto tangent = hl.renderer().renderAov(*s.step, s.params, fb, "tangent");
  const auto position = hl.renderer().renderAov(*s.step, s.params, fb, "position");
  const glm::dmat3 view(glm::mat3(orbitCamera(s.params, float(w) / float(h)).view));
  const double capY = std::cos(M_PI / s.params.i("prec"));
  ModeError e;
  size_t n = 0, nCap = 0;
  for (size_t k = 0; k < size_t(w) * h; ++k) {
    if (position[4 * k + 3] < 0.5f) continue;
    const glm::dvec3 p(position[4 * k], position[4 * k + 1], position[4 * k + 2]);
    const glm::dvec3 exact = view * glm::cross(glm::dvec3(0, 1, 0), p);
    if (glm::length(exact) < 1e-6) continue;
    const glm::dvec3 t(tangent[4 * k], tangent[4 * k + 1], tangent[4 * k + 2]);
    const double deg = glm::degrees(std::atan2(glm::length(glm::cross(t, exact)), glm::dot(t, exact)));
    e.mean += deg, e.max = nanMax(e.max, deg), ++n;
    if (std::abs(p.y) > capY) e.capMean += deg, e.capMax = std::max(e.capMax, deg), ++nCap;
  }
  e.mean /= double(std::max<size_t>(n, 1)), e.capMean /= double(std::max<size_t>(nCap, 1));
  return e;
}

void tangentRows() {
  constexpr int kFrames = 15, kErrorSize = 400;
  std::printf("\n== 10.2 sphere tangent modes (prec 48): angle error against cross(Y,P) at %dx%d seen from 60° "
              "above, ms per frame at %dx%d (%d frames) ==\n", kErrorSize, kErrorSize, kWidth, kHeight, kFrames);
  std::printf("%-18s %10s %10s %12s %12s %10s %10s\n", "tangents", "mean °", "max °", "cap mean °", "cap max °",
              "wall ms", "vtx+idx B");
  Headless& hl = Headless::get();
  gl::Framebuffer fb(kWidth, kHeight);
  nlohmann::json series = nlohmann::json::array();
  // a copy: in a range-for the temporary ParamSet would die before the loop reads its choices (C++20)
  const std::vector<std::string> modes = ParamSet(makeStep("10.2")->params()).decl("tangents").choices;
  for (const std::string& mode : modes) {
    const ModeError e = modeError(mode, kErrorSize, kErrorSize);
    PreparedStep s = prepare("10.2", {"tangents=" + mode});
    FrameStats stats;
    Timing t;
    timeFinished(kFrames, t, [&] { stats = hl.draw(*s.step, s.params, fb); });
    std::printf("%-18s %10.4f %10.3f %12.3f %12.3f %10.2f %10zu\n", mode.c_str(), e.mean, e.max, e.capMean, e.capMax, t.wall(),
                stats.bufferBytes);
    series.push_back({{"tangents", mode}, {"mean_deg", e.mean}, {"max_deg", e.max}, {"cap_mean_deg", e.capMean},
                      {"cap_max_deg", e.capMax}, {"ms", t.wall()}});
  }
  record("10.2_tangent_error", series);
  std::printf("cap: the triangles touching a pole (|y| > cos(π/prec)); derivative stores no tangent attribute\n");
}

void benchNormalMapping(double) {
  encodingRows();
  tangentRows();
}

}  // namespace

CGLAB_PLOTTED_BENCH("10.2", benchNormalMapping);

}  // namespace cglab
