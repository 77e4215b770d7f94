// `cglab bench 10.5`: what a terrain grid costs and how far it lies from the full-resolution surface, from
// 16 vertices a side to one per texel, against the derived default and the tessellation variant; and the
// lecture's moon at low and high prec, plain and tessellated. Errors are the panel's own: per fragment
// against the map sampled at level 0 at that fragment's uv (shaders/10_surface_detail/height_mapping.frag).
#include <cstdio>
#include <memory>

#include "height_field.h"
#include "common/commands/headless.h"
#include "common/bench/bench.h"

namespace cglab {
namespace {

using namespace bench;

struct Row {
  std::string name, mesh;
  std::unique_ptr<Step> step;
  ParamSet params;
  size_t vertices = 0, triangles = 0, bytes = 0;
  Timing timing;
  MeasuredError error;
  bool isDefault = false;
};

// One configuration's error and primitive counts, from one measured frame; its frames are then timed
// unmeasured (the counters' atomics would be part of the cost otherwise).
Row measure(const std::string& name, const std::vector<std::string>& sets, gl::Framebuffer& fb) {
  Headless& h = Headless::get();
  Row row;
  row.name = name, row.step = makeStep("10.5"), row.params = ParamSet(row.step->params()), row.isDefault = sets.empty();
  for (const auto& s : sets) row.params.set(s);
  GLuint query = 0;
  glGenQueries(1, &query);
  h.draw(*row.step, row.params, fb);  // builds the mesh; the next frame's stats no longer count the last row's
  glBeginQuery(GL_PRIMITIVES_GENERATED, query);
  const FrameStats s = h.draw(*row.step, row.params, fb, Measure::Now);
  glEndQuery(GL_PRIMITIVES_GENERATED);
  GLuint64 primitives = 0;
  glGetQueryObjectui64v(query, GL_QUERY_RESULT, &primitives);
  glDeleteQueries(1, &query);
  row.error = measuredError(s.measured->counters);
  row.mesh = row.step->notes(row.params, s.measured->counters).front().text;
  row.triangles = primitives, row.bytes = s.bufferBytes;
  row.vertices = row.error.tesRuns ? row.error.tesRuns : s.vertices;  // tessellated: evaluation-shader runs
  return row;
}

// The rows take turns, a few frames each per round, so that load from other processes falls on all alike.
void timeInTurns(std::vector<Row>& rows, gl::Framebuffer& fb) {
  constexpr int kRounds = 5, kFramesPerRound = 4;
  for (int r = 0; r < kRounds; ++r)
    for (Row& row : rows)
      timeFinished(kFramesPerRound, row.timing, [&] { Headless::get().draw(*row.step, row.params, fb); });
}

// Pareto front: a row is beaten when another is at least as good in cost and in both errors and better in
// one. Costs within `margin` count as equal (ms: the medians of two identical configurations differed by
// 23 % at a load of 3 on these 2 cores), errors and counts compare exactly.
template <class Cost>
bool onFront(const Row& r, const std::vector<Row>& rows, Cost cost, double margin) {
  for (const Row& o : rows) {
    const bool asGood = cost(o) <= cost(r) * (1 + margin) && o.error.rmsHeight <= r.error.rmsHeight &&
                        o.error.rmsNormalDeg <= r.error.rmsNormalDeg;
    const bool better = cost(o) < cost(r) * (1 - margin) || o.error.rmsHeight < r.error.rmsHeight ||
                        o.error.rmsNormalDeg < r.error.rmsNormalDeg;
    if (&o != &r && asGood && better) return false;
  }
  return true;
}

void print(const char* title, const std::vector<Row>& rows) {
  std::printf("\n== %s ==\n", title);
  std::printf("%-26s %-62s %9s %9s %10s %8s %8s %9s %9s %9s  %s\n", "configuration", "mesh", "vertices", "triangles",
              "vtx+idx B", "ms", "ms p90", "RMS h %", "max h %", "RMS n °", "front");
  for (const Row& r : rows) {
    std::string front;
    if (onFront(r, rows, [](const Row& x) { return x.timing.wall(); }, 0.25)) front += "ms ";
    if (onFront(r, rows, [](const Row& x) { return double(x.vertices); }, 0.0)) front += "vertices ";
    if (onFront(r, rows, [](const Row& x) { return double(x.bytes); }, 0.0)) front += "bytes";
    std::printf("%-26s %-62s %9zu %9zu %10zu %8.1f %8.1f %9.3f %9.2f %9.2f  %-19s%s\n", r.name.c_str(), r.mesh.c_str(),
                r.vertices, r.triangles, r.bytes, r.timing.wall(), r.timing.wall(0.9), 100 * r.error.rmsHeight,
                100 * r.error.maxHeight, r.error.rmsNormalDeg,
                front.empty() ? "-" : front.c_str(), r.isDefault ? "  <- default" : "");
  }
}

// The rows for the deck's numbers (`cglab bench 10.5 --json`, or `-o FILE`): errors in % of the relief and degrees.
nlohmann::json series(const std::vector<Row>& rows) {
  nlohmann::json s = nlohmann::json::array();
  for (const Row& r : rows)
    s.push_back({{"configuration", r.name}, {"vertices", r.vertices}, {"bytes", r.bytes}, {"ms", r.timing.wall()},
                 {"rms_height_percent", 100 * r.error.rmsHeight}, {"max_height_percent", 100 * r.error.maxHeight},
                 {"rms_normal_deg", r.error.rmsNormalDeg}});
  return s;
}

void benchHeightMapping(double) {
  gl::Framebuffer fb(kWidth, kHeight);
  std::printf("\n10.5 at %dx%d, default view and parameters (terrain_dem 403x344, height_scale 0.2, normals from\n"
              "the height map); ms: submit + glFinish per frame, median and p90 of 5 rounds of 4 frames, each after\n"
              "%d warm-up, errors not measured while timed. front: not beaten in ms (±25 %%), vertices or vertex\n"
              "bytes together with both RMS errors.\n", kWidth, kHeight, kWarmup);
  std::vector<Row> terrain;
  for (int grid : {16, 32, 64, 128, 256, 403})
    terrain.push_back(measure("grid " + std::to_string(grid) + (grid == 403 ? " (1 per texel)" : ""),
                              {"grid=" + std::to_string(grid)}, fb));
  terrain.push_back(measure("grid 403, lecture normals", {"grid=403", "normals=lecture"}, fb));
  terrain.push_back(measure("derived grid (default, 8 px)", {}, fb));
  terrain.push_back(measure("derived grid, pixel_error 1", {"pixel_error=1"}, fb));
  terrain.push_back(measure("tessellation", {"variant=tessellation"}, fb));
  terrain.push_back(measure("tessellation on grid 16", {"variant=tessellation", "grid=16"}, fb));
  timeInTurns(terrain, fb);
  print("10.5 terrain: grid against the full-resolution surface", terrain);
  record("10.5_terrain", series(terrain));

  std::vector<Row> moon;
  for (int prec : {12, 48, 192})
    moon.push_back(measure("prec " + std::to_string(prec), {"object=moon", "prec=" + std::to_string(prec)}, fb));
  for (int prec : {12, 48})
    moon.push_back(measure("prec " + std::to_string(prec) + " tessellated",
                           {"object=moon", "variant=tessellation", "prec=" + std::to_string(prec)}, fb));
  timeInTurns(moon, fb);
  print("10.5 moon (lunar_height, height_scale 0.2): the lecture's coarse-mesh limit", moon);
  record("10.5_moon", series(moon));
  std::printf("h %%: of the relief |s|·(max h − min h); n °: angle to the full-resolution normal; both per fragment.\n"
              "Tessellated rows count evaluation-shader runs as vertices (a patch evaluates its own edge vertices)\n"
              "and the patch mesh's bytes.\n");
}

}  // namespace

CGLAB_BENCH("10.5", benchHeightMapping);

}  // namespace cglab
