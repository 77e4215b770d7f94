// `cglab bench 10.1`: the procedural bump's frame time against a bare loop without the framework, its
// start-up time, and the lecture sphere's prec sweep: what each resolution costs and how far its flat
// facets are from the true sphere.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/app/headless.h"
#include "common/measure/bench.h"
#include "common/scene/lighting.h"

namespace cglab {
namespace {

using namespace bench;

// The same mesh and program in a bare loop, mirroring ProceduralBump::draw: uniforms are set once, GL state
// once per run of frames, and a frame is only clear + draw. The program comes from a throwaway Resources,
// so its stages and #define preamble are the framework's.
class BareLoop {
 public:
  BareLoop(const ParamSet& p, gl::Framebuffer& fb)
      : mesh_(p.choice("object") == "torus" ? torus(0.5f, 0.2f, p.i("prec"), Position | Normal)
                                            : sphere(p.i("prec"), Position | Normal)),
        prog_(once_.program({"10_surface_detail/procedural_bump.vert", "10_surface_detail/procedural_bump.frag"}, p)),
        fb_(fb) {
    const Frame f{orbitCamera(p, float(fb.width()) / float(fb.height())), fb.width(), fb.height(), 0, once_};
    f.use(prog_, p, glm::mat4(1));
    uploadAds(prog_, p, f.camera.view);
    glCreateBuffers(1, &counters_);
    glNamedBufferStorage(counters_, sizeof(Counters), nullptr, 0);
    glCreateQueries(GL_TIME_ELAPSED, 1, &query_);
  }
  ~BareLoop() {
    glDeleteQueries(1, &query_);
    glDeleteBuffers(1, &counters_);
  }
  void time(int frames, Timing& t) {
    prog_.use();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, counters_);  // the shader counts events; nobody reads them
    fb_.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    auto submit = [&] {
      fb_.clear();
      mesh_.draw();
    };
    auto timedSubmit = [&] {
      glBeginQuery(GL_TIME_ELAPSED, query_);
      submit();
      glEndQuery(GL_TIME_ELAPSED);
    };
    auto gpuMs = [&] {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
      return ns * 1e-6;
    };
    timeFinished(frames, t, timedSubmit, gpuMs);
    timePipelined(frames, t, submit);
  }

 private:
  const gl::Mesh mesh_;
  Resources once_;
  gl::Program& prog_;
  gl::Framebuffer& fb_;
  GLuint counters_ = 0, query_ = 0;
};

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
    for (const glm::dvec3& q : {p0, p1, p2, centroid}) e.maxAngleDeg = std::max(e.maxAngleDeg, angleDeg(n, q));
    e.maxGap = std::max(e.maxGap, 1 - glm::dot(n, p0));
  }
  return e;
}

void benchProceduralBump(double contextMs) {
  Headless& h = Headless::get();
  gl::Framebuffer fb(kWidth, kHeight);
  auto step = makeStep("10.1");
  ParamSet p(step->params());
  // The framework's frame: Renderer::drawFrame, with its cache lookups, shader-file checks, parameter upload
  // and counter reset and read-back. Its GPU time is the Renderer's own query around the pass, read two
  // frames late; after the warm-up those are frames of the same kind.
  FrameStats s;
  auto drawFrame = [&] { s = h.draw(*step, p, fb); };
  auto frameGpuMs = [&] { return s.gpuMs; };

  std::printf("\n== 10.1 start to first frame (%dx%d, torus; fresh process: median of 3 runs) ==\n", kWidth, kHeight);
  auto row = [](const std::string& what, double ms) { std::printf("%-86s %8.1f ms\n", what.c_str(), ms); };
  if (contextMs >= 0) {
    const auto t0 = Clock::now();
    drawFrame();
    glFinish();
    const double firstMs = msSince(t0);
    row("this process: EGL context + renderer", contextMs);
    row("this process: first frame (mesh build, shader compile, draw, counter read-back, glFinish)", firstMs);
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

  // Framework and bare loop alternate in rounds, so load from other processes falls on both alike.
  constexpr int kRounds = 10, kFramesPerRound = 10;
  std::printf("\n== 10.1 frame time at %dx%d, default parameters: %d rounds of %d frames, each after %d warm-up ==\n",
              kWidth, kHeight, kRounds, kFramesPerRound, kWarmup);
  std::printf("%-7s %-10s %9s %9s %9s %9s %10s %9s %9s %10s %6s\n", "object", "loop", "wall ms", "wall p90", "GPU ms",
              "GPU p90", "pipelined", "vertices", "triangles", "vtx+idx B", "tex B");
  std::vector<std::pair<Timing, Timing>> loops;
  for (const char* object : {"torus", "sphere"}) {
    p.set("object", object);
    BareLoop bareLoop(p, fb);
    Timing framework, bare;
    for (int r = 0; r < kRounds; ++r) {
      timeFinished(kFramesPerRound, framework, drawFrame, frameGpuMs);
      timePipelined(kFramesPerRound, framework, drawFrame);
      bareLoop.time(kFramesPerRound, bare);
    }
    for (const auto& [name, t] : {std::pair{"framework", &framework}, std::pair{"bare loop", &bare}})
      std::printf("%-7s %-10s %9.2f %9.2f %9.2f %9.2f %10.2f %9zu %9zu %10zu %6zu\n", object, name, t->wall(),
                  t->wall(0.9), t->gpu(), t->gpu(0.9), t->pipelined(), s.vertices, s.triangles, s.bufferBytes,
                  s.textureBytes);
    loops.emplace_back(framework, bare);
  }
  std::printf("wall: submit + glFinish per frame, median and p90; pipelined: ms per frame of %d frames submitted\n"
              "back to back with one glFinish (median of the rounds)\n", kFramesPerRound);
  if (gl::rendererString().find("llvmpipe") != std::string::npos)
    std::printf("GPU: llvmpipe restarts GL_TIME_ELAPSED in every 64x64 tile a thread draws (Mesa lp_rast.c), so it\n"
                "spans only the last tiles, not the frame: compare wall and pipelined\n");
  std::printf("\n== 10.1 framework overhead vs the bare loop (medians; goal: wall and pipelined at most +10 %%) ==\n");
  std::printf("%-7s %9s %10s %9s  %s\n", "object", "wall", "pipelined", "GPU", "goal");
  for (size_t k = 0; k < loops.size(); ++k) {
    const auto& [fw, bare] = loops[k];
    const double wall = 100 * (fw.wall() / bare.wall() - 1), pipelined = 100 * (fw.pipelined() / bare.pipelined() - 1);
    std::printf("%-7s %+8.1f%% %+9.1f%% %+8.1f%%  %s\n", k == 0 ? "torus" : "sphere", wall, pipelined,
                100 * (fw.gpu() / bare.gpu() - 1), std::max(wall, pipelined) <= 10 ? "met" : "missed");
  }

  // One unit at the sphere's distance d spans H / (2·d·tan(fov/2)) pixels (45° vertical field of view).
  const double pxPerUnit = kHeight / (2 * p.f("cam_distance") * std::tan(glm::radians(22.5)));
  constexpr int kSweepFrames = 20;
  std::printf("\n== 10.1 sphere prec sweep at %dx%d: cost and facet error against the unit sphere "
              "(%d frames; px at distance %.1f, %.0f px/unit) ==\n", kWidth, kHeight, kSweepFrames,
              p.f("cam_distance"), pxPerUnit);
  std::printf("%6s %9s %9s %12s %9s %9s %12s %12s %9s\n", "prec", "vertices", "triangles", "vtx+idx B", "wall ms",
              "GPU ms", "max angle °", "max gap/r", "gap px");
  p.set("object", "sphere");
  for (int prec : {8, 16, 24, 32, 48, 64, 96, 128, 256, 512}) {
    p.set("prec", std::to_string(prec));
    const MeshData mesh = sphere(prec, Position | Normal);
    const FacetError e = facetError(mesh);
    Timing t;
    timeFinished(kSweepFrames, t, drawFrame, frameGpuMs);
    std::printf("%6d %9zu %9zu %12zu %9.2f %9.2f %12.4f %12.3e %9.4f\n", prec, mesh.vertexCount(), mesh.triangleCount(),
                mesh.vertexBytes() + mesh.indexBytes(), t.wall(), t.gpu(), e.maxAngleDeg, e.maxGap, e.maxGap * pxPerUnit);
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

CGLAB_BENCH("10.1", benchBumpAndFlips);

}  // namespace cglab
