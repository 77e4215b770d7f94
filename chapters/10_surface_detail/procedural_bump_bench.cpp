// `cglab bench 10.1`: the procedural bump's start-up time, the lecture sphere's prec sweep (what each
// resolution costs and how far its flat facets are from the true sphere) and the share of flipped normals
// against a. Its frame time against a bare loop sharing no code with CG Lab is in `cglab bench speed`.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/commands/headless.h"
#include "common/bench/bench.h"
#include "common/scene/lighting.h"
#include "common/measure/statistics.h"

namespace cglab {
namespace {

using namespace bench;

// The flat facets of the lecture's sphere against the true unit sphere, in double from the float mesh.
// Per triangle, its face normal n = normalize((p1-p0)×(p2-p0)) against the true normal q/|q| at the three
// vertices and the centroid; and the facet's gap: its plane lies n·p0 from the origin, so 1 - n·p0 is how
// deep the plane dips below the sphere (at the triangle's circumcentre; an upper bound where that falls
// outside the triangle).
struct FacetError {
  double maxAngleDeg = 0, maxGap = 0;  // gap as a fraction of the radius
};
FacetError facetError(const MeshData& m) {
  auto angleDeg = [](const glm::dvec3& u, const glm::dvec3& v) {
    return glm::degrees(std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v)));  // exact for small angles
  };
  FacetError e;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 p0(m.positions[m.indices[t]]), p1(m.positions[m.indices[t + 1]]),
        p2(m.positions[m.indices[t + 2]]);
    const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
    const double longest = std::max({glm::length(p1 - p0), glm::length(p2 - p1), glm::length(p0 - p2)});
    if (glm::length(c) < 1e-9 * longest * longest) continue;  // the pole rows' zero-area triangles: no pixels
    const glm::dvec3 centroid = (p0 + p1 + p2) / 3.0;
    glm::dvec3 n = glm::normalize(c);
    if (glm::dot(n, centroid) < 0) n = -n;  // outward: flatness is measured here, not winding
    for (const glm::dvec3& q : {p0, p1, p2, centroid}) e.maxAngleDeg = nanMax(e.maxAngleDeg, angleDeg(n, q));
    e.maxGap = nanMax(e.maxGap, 1 - glm::dot(n, p0));
  }
  return e;
}

void benchProceduralBump(double contextMs) {
  Headless& h = Headless::get();
  gl::Framebuffer fb(kWidth, kHeight);
  auto step = makeStep("10.1");
  ParamSet p(step->params());
  FrameStats s;
  auto drawFrame = [&] { s = h.draw(*step, p, fb); };  // what a frame costs a student: nothing measured

  std::printf("\n== 10.1 start to first frame (%dx%d, torus; fresh process: median of 3 runs) ==\n", kWidth, kHeight);
  auto row = [](const std::string& what, double ms) { std::printf("%-86s %8.1f ms\n", what.c_str(), ms); };
  if (contextMs >= 0) {
    const auto t0 = Clock::now();
    drawFrame();
    glFinish();
    const double firstMs = msSince(t0);
    row("this process: EGL context + renderer", contextMs);
    row("this process: first frame (mesh build, shader compile, draw, glFinish)", firstMs);
    row("this process: context creation to first frame finished", contextMs + firstMs);
  } else {
    std::printf("this process: not measured, a GL context existed before bench started\n");
  }
  for (bool cache : {false, true}) {
    std::vector<double> runs;
    for (int k = 0; k < 3; ++k) runs.push_back(timeFreshRender("10.1", cache));
    row(std::string("fresh process: `cglab render` spawn to exit, PNG write included, shader cache ") +
            (cache ? "on" : "off"), quantile(runs, 0.5));
  }

  // One unit at the sphere's distance d spans H / (2·d·tan(fov/2)) pixels (45° vertical field of view).
  const double pxPerUnit = kHeight / (2 * p.f("cam_distance") * std::tan(glm::radians(22.5)));
  constexpr int kSweepFrames = 20;
  std::printf("\n== 10.1 sphere prec sweep at %dx%d: cost and facet error against the unit sphere "
              "(%d frames; px at distance %.1f, %.0f px/unit) ==\n", kWidth, kHeight, kSweepFrames,
              p.f("cam_distance"), pxPerUnit);
  std::printf("%6s %9s %9s %12s %9s %12s %12s %9s\n", "prec", "vertices", "triangles", "vtx+idx B", "wall ms",
              "max angle °", "max gap/r", "gap px");
  p.set("object", "sphere");
  for (int prec : {8, 16, 24, 32, 48, 64, 96, 128, 256, 512}) {
    p.set("prec", std::to_string(prec));
    const MeshData mesh = sphere(prec, Position | Normal);
    const FacetError e = facetError(mesh);
    Timing t;
    timeFinished(kSweepFrames, t, drawFrame);
    std::printf("%6d %9zu %9zu %12zu %9.2f %12.4f %12.3e %9.4f\n", prec, mesh.vertexCount(), mesh.triangleCount(),
                mesh.vertexBytes() + mesh.indexBytes(), t.wall(), e.maxAngleDeg, e.maxGap, e.maxGap * pxPerUnit);
  }
}

// The share of covered pixels whose perturbed normal faces away from the geometric one, against a: zero
// below a = 1/√3 for the lecture's formula (|a·sin| ≤ a per component), and always for surface_gradient.
void flipShareSweep() {
  constexpr int kW = 320, kH = 240;
  std::printf("\n== 10.1 normals facing away (share of covered pixels, %dx%d, b = 100) against a ==\n", kW, kH);
  std::printf("%6s %16s %16s %20s\n", "a", "lecture torus", "lecture sphere", "surface_gradient");
  nlohmann::json series = nlohmann::json::array();
  Headless& h = Headless::get();
  gl::Framebuffer fb(kW, kH);
  auto share = [&](const std::vector<std::string>& sets) {
    PreparedStep s = prepare("10.1", sets);
    const auto n = h.renderer().renderAov(*s.step, s.params, fb, "normal");
    const auto g = h.renderer().renderAov(*s.step, s.params, fb, "geonormal");
    size_t covered = 0, flipped = 0;
    for (size_t k = 0; k < size_t(kW) * kH; ++k)
      if (n[4 * k + 3] > 0.5f)
        ++covered, flipped += n[4 * k] * g[4 * k] + n[4 * k + 1] * g[4 * k + 1] + n[4 * k + 2] * g[4 * k + 2] < 0;
    return double(flipped) / double(std::max<size_t>(covered, 1));
  };
  for (int k = 0; k <= 20; ++k) {
    const std::string a = "a=" + std::to_string(k * 0.1);
    const double torus = share({a, "object=torus"}), sphere = share({a, "object=sphere"});
    const double gradient = std::max(share({a, "object=torus", "variant=surface_gradient"}),
                                     share({a, "object=sphere", "variant=surface_gradient"}));
    std::printf("%6.2f %15.2f%% %15.2f%% %19.2f%%\n", k * 0.1, 100 * torus, 100 * sphere, 100 * gradient);
    series.push_back({{"a", k * 0.1}, {"lecture_torus", torus}, {"lecture_sphere", sphere}, {"surface_gradient", gradient}});
  }
  record("10.1_flip_share_vs_a", series);
}

void benchBumpAndFlips(double contextMs) {
  benchProceduralBump(contextMs);
  flipShareSweep();
}

}  // namespace

CGLAB_PLOTTED_BENCH("10.1", benchBumpAndFlips);

}  // namespace cglab
