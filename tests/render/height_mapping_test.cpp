// Step 10.5 against references computed in double on the CPU: the displaced grid through h(uv)·scale of
// height maps the test writes, the displaced surface's analytic normal, and the error the panel measures.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "common/assets/dem.h"
#include "common/gl/context.h"
#include "common/gl/tier.h"
#include "chapters/10_surface_detail/height_field.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;
namespace fs = std::filesystem;

namespace {

class HeightMapping : public ::testing::Test {
 protected:
  void SetUp() override { errors = gl::debugErrorCount(); }
  void TearDown() override { EXPECT_EQ(gl::debugErrorCount(), errors) << gl::lastDebugError(); }
  int errors = 0;
};

const std::string& folder() {
  static const std::string dir = [] {
    const fs::path d = tmpRoot() / ("height_mapping_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d.string();
  }();
  return dir;
}

using HeightFn = std::function<double(double u, double v)>;

// A w×h 16-bit grey map. A terrain's texels are posts: texel x of image row r holds h(x/(w−1), 1 − r/(h−1)).
// The moon's are cells of its equirectangular map: h((x + ½)/w, 1 − (r + ½)/h).
enum class Texels { Posts, Cells };
std::string writeMap(const std::string& name, int w, int h, const HeightFn& f, Texels t = Texels::Posts) {
  std::vector<std::uint16_t> px;
  const double half = t == Texels::Cells ? 0.5 : 0, du = t == Texels::Cells ? w : std::max(w - 1, 1),
               dv = t == Texels::Cells ? h : std::max(h - 1, 1);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) px.push_back(std::uint16_t(std::lround(f((x + half) / du, 1 - (r + half) / dv) * 65535)));
  const std::string path = folder() + "/" + name + ".png";
  writePng16(path, w, h, 1, px);
  return path;
}

// The map of `sets` as the step's texture holds it, every mip level read back (HeightMapping::draw's options).
HeightField fieldOf(const std::vector<std::string>& sets) {
  const PreparedStep p = prepare("10.5", sets);
  const bool moon = p.params.choice("object") == "moon";
  const gl::TextureOptions opt{gl::MinFilter::Trilinear, 1, false, moon, false};
  return readHeightField(Headless::get().renderer().resources().texture(p.params, moon ? "moon_heightmap" : "heightmap", opt), moon);
}

const HeightFn ramp = [](double u, double) { return u; };
const HeightFn sine = [](double u, double v) { return 0.5 + 0.5 * std::sin(2 * M_PI * 3 * u) * std::sin(2 * M_PI * 2 * v); };

// The view straight down onto the terrain, which then fills most of a square frame.
std::vector<std::string> topView(std::vector<std::string> sets) {
  for (const char* s : {"cam_pitch=89", "cam_yaw=0", "cam_distance=2.5"}) sets.push_back(s);
  return sets;
}

// planeGrid's surface through the vertex heights s·f(vertex uv) of an nu×nv grid, at uv: the cell's two
// triangles split along the diagonal from its upper right to its lower left vertex.
double gridSurface(const HeightFn& f, int nu, int nv, double s, glm::dvec2 uv) {
  const double gx = std::clamp(uv.x, 0.0, 1.0) * (nu - 1), gy = (1 - std::clamp(uv.y, 0.0, 1.0)) * (nv - 1);
  const int j = std::min(int(gx), nu - 2), i = std::min(int(gy), nv - 2);
  const double fx = gx - j, fy = gy - i;
  auto h = [&](int col, int row) { return s * f(double(col) / (nu - 1), 1 - double(row) / (nv - 1)); };
  return fx + fy <= 1 ? h(j, i) + fx * (h(j + 1, i) - h(j, i)) + fy * (h(j, i + 1) - h(j, i))
                      : h(j + 1, i + 1) + (1 - fx) * (h(j, i + 1) - h(j + 1, i + 1)) + (1 - fy) * (h(j + 1, i) - h(j + 1, i + 1));
}

struct Comparison {
  size_t covered = 0;
  double maxAbs = 0, rms = 0;
};
template <class F>
Comparison compareHeight(const Render& r, F&& reference) {
  Comparison c;
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    const double d = r.at("position", k).y - reference(glm::dvec2(r.at("uv", k)));
    c.maxAbs = nanMax(c.maxAbs, std::abs(d));
    c.rms += d * d;
    ++c.covered;
  }
  c.rms = std::sqrt(c.rms / double(std::max<size_t>(c.covered, 1)));
  return c;
}

// A render and the panel's lines for it.
struct Shown {
  Render r;
  std::vector<Note> notes;
  MeasuredError measured;
};
Shown show(const std::vector<std::string>& sets, int w = 128, int h = 128) {
  PreparedStep p = prepare("10.5", sets);
  Headless& hl = Headless::get();
  gl::Framebuffer fb(w, h, gl::ColorFormat::Float);
  Shown s;
  s.r.w = w, s.r.h = h;
  hl.draw(*p.step, p.params, fb);  // a frame's stats still count the meshes the frame before used
  s.r.stats = hl.draw(*p.step, p.params, fb, Measure::Now);
  s.r.color = fb.readColorFloat();
  s.notes = p.step->notes(p.params, s.r.counters());
  s.measured = measuredError(s.r.counters());
  for (const auto& a : p.step->aovs()) s.r.aovs[a] = hl.renderer().renderAov(*p.step, p.params, fb, a);
  return s;
}

std::string inputError(const std::vector<std::string>& sets) {
  try {
    renderStep("10.5", sets, 32, 32);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// Whether this GL tier draws `variant` (the suite runs on each tier, tests/CMakeLists.txt): OpenGL ES 3.0 has
// no tessellation, and there the tessellated variant must be refused with that reason; a loop over the
// variants then checks the vertex one alone.
bool drawnHere(const std::string& variant) {
  try {
    prepare("10.5", {variant});
    return true;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no tessellation shaders"), std::string::npos) << e.what();
    EXPECT_TRUE(gl::requestedTier() == gl::Tier::Es30) << "only ES 3.0 lacks tessellation: " << e.what();
    return false;
  }
}

}  // namespace

// height_scale = 0 adds vertNormal·(h·0) = +0 to every coordinate: the grid stays exactly flat whatever
// the map, and equals the grid of an all-black map at any scale, bit for bit, in both variants.
TEST_F(HeightMapping, ZeroScaleIsTheFlatGridBitForBit) {
  const std::string black = writeMap("black", 33, 33, [](double, double) { return 0.0; });
  const std::string sineMap = writeMap("sine33", 33, 33, sine), rampMap = writeMap("ramp33", 33, 33, ramp);
  for (const char* variant : {"variant=vertex", "variant=tessellation"}) {
    if (!drawnHere(variant)) continue;
    SCOPED_TRACE(variant);
    auto render = [&](const std::string& map, const char* scale) {
      return renderStep("10.5", topView({"heightmap=" + map, scale, variant, "grid=33"}), 96, 96);
    };
    const Render flat = render(black, "height_scale=0.2"), a = render(sineMap, "height_scale=0"),
                 b = render(rampMap, "height_scale=0");
    size_t covered = 0;
    for (size_t k = 0; k < flat.pixels(); ++k)
      if (flat.covered(k)) {
        ++covered;
        ASSERT_EQ(flat.aovs.at("position")[4 * k + 1], 0.0f);
      }
    EXPECT_GT(covered, flat.pixels() / 2);
    for (const Render* r : {&a, &b}) {
      EXPECT_EQ(r->aovs.at("position"), flat.aovs.at("position"));
      EXPECT_EQ(r->aovs.at("normal"), flat.aovs.at("normal"));
    }
  }
}

// Negative scales push the surface in and huge ones stretch it, but nothing turns NaN or infinite:
// normals are normalized only where float32 can (safeNormalize), the rest is products of finite numbers.
TEST_F(HeightMapping, ExtremeScalesStayFinite) {
  for (const char* object : {"object=terrain", "object=moon"})
    for (const char* variant : {"variant=vertex", "variant=tessellation"})
      for (const char* normals : {"normals=lecture", "normals=from_height"})
        if (drawnHere(variant))
        for (const char* scale : {"height_scale=1000", "height_scale=-1000", "height_scale=-1.5"}) {
          SCOPED_TRACE(std::string(object) + " " + variant + " " + normals + " " + scale);
          const Render r = renderStep("10.5", {object, variant, normals, scale, "prec=12", "cam_distance=20"}, 64, 48);
          EXPECT_TRUE(allFinite(r.color));
          for (const auto& [name, data] : r.aovs) EXPECT_TRUE(allFinite(data)) << name;
        }
}

// At every covered pixel, position.y is the grid's surface through s·h(vertex uv), so at a vertex pixel
// it is h(uv)·s, for s = ±0.2 (negative: white is lowest). The map has one texel per vertex (grid = 65
// on 65×65), so each vertex reads its own texel at level 0. What bounds 5e-5·|s| (1e-5): 16-bit
// quantization, 1.5e-6 here, and the float32 interpolation of uv, whose ~2e-6 moves along slopes of up to
// 1.9 on the sine (measured: 1.5e-6 on the ramp, 4.7e-6 on the sine). The tessellated surface (patches on
// the same grid, within 0.1 px) places vertices of its own between the mesh's, on the map's bilinear surface:
// it meets the grid's only where that is linear across every cell, on the ridges h(u) (constant in v). (On a
// planar map every grid spacing is exact, the spacing allowed is the coarsest and its mip level's border
// texels are averages: the ramp tessellated is off by up to 0.049 at the border.)
TEST_F(HeightMapping, PositionIsHeightTimesScale) {
  const HeightFn ridges = [](double u, double) { return 0.5 + 0.5 * std::sin(2 * M_PI * 3 * u); };
  for (const char* variant : {"variant=vertex", "variant=tessellation"})
    for (const auto& [name, f] : {std::pair{"ramp", ramp}, std::pair{"ridges", ridges}, std::pair{"sine", sine}})
      for (double s : {0.2, -0.2}) {
        if ((std::string(variant) == "variant=tessellation" && std::string(name) != "ridges") || !drawnHere(variant)) continue;
        SCOPED_TRACE(std::string(variant) + " " + name + " s=" + std::to_string(s));
        const std::string map = writeMap(std::string(name) + "65", 65, 65, f);
        const Render r = renderStep(
            "10.5", topView({"heightmap=" + map, "grid=65", "height_scale=" + std::to_string(s), variant, "pixel_error=0.1"}),
            192, 192);
        const Comparison c = compareHeight(r, [&, f = f](glm::dvec2 uv) { return gridSurface(f, 65, 65, s, uv); });
        std::printf("%s %s s=%+.1f: max |y - ref| = %.3g over %zu pixels\n", variant, name, s, c.maxAbs, c.covered);
        ASSERT_GT(c.covered, r.pixels() / 2);
        EXPECT_LT(c.maxAbs, 5e-5 * std::abs(s));
        for (size_t k = 0; k < r.pixels(); ++k)  // the height AOV is the h the vertex shader sampled
          if (r.covered(k)) {
            ASSERT_NEAR(r.at("position", k).y, s * r.at("height", k).x, 1e-6);
          }
      }
}

// A grid coarser than the map reads the mip level whose texels lie as far apart as its vertices: grid 65 on
// a 129-post map is level log2(128/64) = 1. On columns alternating 0 and 1 the vertices' own posts are all 0,
// level 1 (llvmpipe's filter of a map not a power of two) 0.51 to 0.99: the reference is the grid's surface
// through the texture's level 1, read back and sampled on the CPU in double at the vertices' st. What
// bounds 1e-5: float32 st and interpolation (measured 8.8e-8; level 0 would be off by 0.1).
TEST_F(HeightMapping, CoarseGridReadsTheMatchingMipLevel) {
  const std::string map = writeMap("columns129", 129, 129, [](double u, double) { return std::fmod(std::round(u * 128), 2); });
  const std::vector<std::string> sets = topView({"heightmap=" + map, "grid=65"});
  const HeightField f = fieldOf(sets);
  const Render r = renderStep("10.5", sets, 160, 160);
  const HeightFn level1 = [&](double u, double v) { return f.sample(f.postCoord({u, v}), 1.0); };
  const Comparison c = compareHeight(r, [&](glm::dvec2 uv) { return gridSurface(level1, 65, 65, 0.2, uv); });
  std::printf("grid 65 on 129 posts: max |y - ref(level 1)| = %.3g over %zu pixels; level 1 spans %.4f..%.4f\n",
              c.maxAbs, c.covered, *std::min_element(f.levels[1].h.begin(), f.levels[1].h.end()),
              *std::max_element(f.levels[1].h.begin(), f.levels[1].h.end()));
  ASSERT_GT(c.covered, r.pixels() / 2);
  EXPECT_LT(c.maxAbs, 1e-5);
}

// The moon: every point moves along its sphere normal N = P by s·h, so |p| = 1 + s·h(v) and the shading
// normal is that of X(u, v) = S(u, v)·(1 + s·h(v)), X_u × X_v in double, for h = ½ − ½·cos 2πv (a 256×128
// map, 0 at the poles, 1 at the equator), s = 0.2, at 0.1 < v < 0.9. What bounds |p| − 1: the chords
// between vertices, in u up to 2π/192 apart on the prec-192 sphere, whose cells sink (a² + b²)/8 = 1.7e-4
// below it (measured 2.8e-4, bound 5e-4); tessellated within 0.1 px, the vertices lie 4 texels apart
// (2π/64), sagitta 1.2e-3, and s·h bends 4.8e-4 between them (measured 1.7e-3, bound 2.5e-3). The normal:
// its linear interpolation across those chords (measured 0.027° and 0.14°, bounds 0.1° and 0.3°).
TEST_F(HeightMapping, MoonIsDisplacedAlongItsNormal) {
  const auto h = [](double v) { return 0.5 - 0.5 * std::cos(2 * M_PI * v); };
  const std::string map = writeMap("moon_bands", 256, 128, [&](double, double v) { return h(v); }, Texels::Cells);
  const double s = 0.2;
  struct Case {
    const char *variant, *prec;
    double radiusBound, normalBoundDeg;
  };
  for (const Case& m : {Case{"variant=vertex", "prec=192", 5e-4, 0.1}, Case{"variant=tessellation", "prec=48", 2.5e-3, 0.3}}) {
    if (!drawnHere(m.variant)) continue;
    SCOPED_TRACE(m.variant);
    const std::vector<std::string> sets = {"object=moon", "moon_heightmap=" + map, "height_scale=0.2", m.prec, m.variant,
                                           "pixel_error=0.1", "cam_distance=2.6", "cam_pitch=20"};
    const Render r = renderStep("10.5", sets, 160, 160);
    const glm::dmat3 view(glm::mat3(orbitCamera(prepare("10.5", sets).params, 1.0f).view));
    auto X = [&](double u, double v) {
      const glm::dvec3 S(-std::cos(2 * M_PI * u) * std::sin(M_PI * v), -std::cos(M_PI * v), std::sin(2 * M_PI * u) * std::sin(M_PI * v));
      return S * (1 + s * h(v));
    };
    size_t covered = 0;
    double radius = 0, normal = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      const glm::dvec3 uv = r.at("uv", k);
      if (!r.covered(k) || uv.y < 0.1 || uv.y > 0.9) continue;
      ++covered;
      radius = nanMax(radius, std::abs(glm::length(r.at("position", k)) - 1 - s * h(uv.y)));
      const double e = 1e-6;
      const glm::dvec3 n = glm::cross(X(uv.x + e, uv.y) - X(uv.x - e, uv.y), X(uv.x, uv.y + e) - X(uv.x, uv.y - e));
      normal = nanMax(normal, angleDeg(r.at("normal", k), view * (glm::dot(n, X(uv.x, uv.y)) > 0 ? n : -n)));
    }
    std::printf("%s: max ||p| - 1 - s·h| = %.3g, normal %.3g° over %zu pixels\n", m.variant, radius, normal, covered);
    ASSERT_GT(covered, r.pixels() / 4);
    EXPECT_LT(radius, m.radiusBound);
    EXPECT_LT(normal, m.normalBoundDeg);
  }
}

// The grid's error against h(uv)·s grows with every halving of the vertices, measured on the AOVs and by
// the panel's own counters, which agree: both compare with the full-resolution surface at each pixel. The
// panel's is the map's bilinear surface, the AOVs' the analytic sine: they differ by up to
// (Δ²/8)·(|h_uu| + |h_vv|)·s = 3.9e-4 at Δ = 1/128, which bounds the agreement at the finest grid.
TEST_F(HeightMapping, ErrorGrowsAsTheGridCoarsens) {
  const std::string map = writeMap("sine129", 129, 129, sine);
  double last = 0;
  for (int grid : {129, 65, 33, 17, 9, 5}) {
    SCOPED_TRACE(grid);
    const Shown s = show(topView({"heightmap=" + map, "grid=" + std::to_string(grid)}), 160, 160);
    const Comparison c = compareHeight(s.r, [&](glm::dvec2 uv) { return 0.2 * sine(uv.x, uv.y); });
    const double panel = s.measured.rmsHeight * 0.2;  // the map spans 0..1: relief = |s|
    std::printf("grid %3d: RMS height error %.3g (AOVs), %.3g (panel), max %.3g\n", grid, c.rms, panel, c.maxAbs);
    ASSERT_GT(c.covered, s.r.pixels() / 2);
    EXPECT_GT(c.rms, last);
    const double bilinear = 0.2 * 0.5 * std::pow(2 * M_PI, 2) * (9 + 4) / 8 / (128.0 * 128.0);
    EXPECT_NEAR(panel, c.rms, 0.1 * c.rms + bilinear);
    last = c.rms;
  }
}

// `lecture` keeps the flat normal, so lighting ignores the relief; `from_height` matches the displaced
// surface's normal (−s·∂h/∂u / 2, 1, s·∂h/∂v / 2). What bounds 0.5° on 99 % of the pixels: the vertex
// normals are central differences one texel apart, whose slope is short by 1 − sin(kΔ)/(kΔ) = 0.36 % for
// this sine at 129 texels (kΔ = 0.15 rad), at most 0.1°, and they are interpolated linearly across a
// texel, which cuts the turning normal's arc by about (kΔ)²/8 of its swing, ~0.1°; the 1 % allows for
// silhouette pixels. (At 65 texels both errors quadruple and 58 % of the pixels exceed 0.5°.) The
// tessellated patches on the same grid, within 0.1 px, take their normals one texel apart too (s = 0.2 and
// `from_height` only: 32k patches take 1.5 s a frame).
TEST_F(HeightMapping, NormalsFromHeightFollowTheSurfaceAndTheLecturesDoNot) {
  const std::string map = writeMap("sine129n", 129, 129, sine);
  for (const auto& [variant, s] : {std::pair{"variant=vertex", 0.2}, std::pair{"variant=vertex", -0.2},
                                   std::pair{"variant=tessellation", 0.2}}) {
    if (!drawnHere(variant)) continue;
    SCOPED_TRACE(std::string(variant) + " s=" + std::to_string(s));
    const std::vector<std::string> sets =
        topView({"heightmap=" + map, "grid=129", "height_scale=" + std::to_string(s), variant, "pixel_error=0.1"});
    const Render r = renderStep("10.5", sets, 160, 160);
    const glm::dmat3 view(glm::mat3(orbitCamera(prepare("10.5", sets).params, 1.0f).view));
    size_t covered = 0, within = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (!r.covered(k)) continue;
      const glm::dvec3 uv = r.at("uv", k);
      const double e = 1e-5;
      const double hu = (sine(uv.x + e, uv.y) - sine(uv.x - e, uv.y)) / (2 * e);
      const double hv = (sine(uv.x, uv.y + e) - sine(uv.x, uv.y - e)) / (2 * e);
      ++covered;
      within += angleDeg(r.at("normal", k), view * glm::dvec3(-s * hu / 2, 1, s * hv / 2)) <= 0.5;
    }
    std::printf("%s s=%+.1f: %.2f %% within 0.5° over %zu pixels\n", variant, s, 100.0 * within / covered, covered);
    ASSERT_GT(covered, r.pixels() / 2);
    EXPECT_GE(double(within), 0.99 * covered);
    if (std::string(variant) == "variant=tessellation") continue;
    std::vector<std::string> lecture = sets;
    lecture.push_back("normals=lecture");
    const Render l = renderStep("10.5", lecture, 160, 160);
    size_t lectureCovered = 0;
    for (size_t k = 0; k < l.pixels(); ++k)
      if (l.covered(k)) {
        ++lectureCovered;
        ASSERT_LT(angleDeg(l.at("normal", k), view * glm::dvec3(0, 1, 0)), 1e-3);
      }
    ASSERT_GT(lectureCovered, l.pixels() / 2);
  }
}

// The lecture's limit: a coarse mesh cannot carry the map (terrain grid 8, moon prec 12), a fine one can
// (prec 192); tessellating the same coarse mesh brings the error down without more vertices in memory.
TEST_F(HeightMapping, TessellationFixesTheCoarseMeshLimit) {
  const auto error = [](std::vector<std::string> sets) {  // tessellation within 1 px (the default allows 8)
    sets.push_back("pixel_error=1");
    return show(sets, 160, 120).measured.rmsHeight;
  };
  const double terrainCoarse = error({"grid=8"}), terrainTess = error({"grid=8", "variant=tessellation"});
  const double moonCoarse = error({"object=moon", "prec=12"}), moonFine = error({"object=moon", "prec=192"});
  const double moonTess = error({"object=moon", "prec=12", "variant=tessellation"});
  std::printf("RMS height error, %% of the relief: terrain grid 8 %.2f, tessellated %.2f; moon prec 12 %.2f, "
              "tessellated %.2f, prec 192 %.2f\n", 100 * terrainCoarse, 100 * terrainTess, 100 * moonCoarse,
              100 * moonTess, 100 * moonFine);
  EXPECT_LT(terrainTess, 0.3 * terrainCoarse);
  EXPECT_LT(moonFine, 0.5 * moonCoarse);
  EXPECT_LT(moonTess, 0.5 * moonCoarse);
}

// The derived grid: never more vertices than texels, fewer from further away, 2×2 for a flat map, and its
// measured height error on screen within about the pixel it promises.
TEST_F(HeightMapping, DerivedGridModelsOnlyWhatTheViewNeeds) {
  const size_t texels = 403 * 344;  // terrain_dem
  const Shown near = show({"pixel_error=1"}, 256, 192), far = show({"pixel_error=1", "cam_distance=12"}, 256, 192);
  const Shown flat = show({"pixel_error=1", "height_scale=0"}, 256, 192);
  const Shown byDefault = show({}, 256, 192);  // 8 px: fewer vertices than within 1 px
  EXPECT_LT(byDefault.r.stats.vertices, near.r.stats.vertices);
  EXPECT_LE(near.r.stats.vertices, texels);
  EXPECT_LT(far.r.stats.vertices, near.r.stats.vertices);
  EXPECT_EQ(flat.r.stats.vertices, 4u);
  // the panel's two numbers for it: the CPU's bound at the posts within pixel_error (here 1 px), and
  // the measured error against the full-resolution surface within about that pixel (the measured bound
  // takes the worst fragment as if at the nearest point, so it may exceed the posts' bound: 2 px)
  for (const Shown* s : {&near, &far}) {
    double posts = -1, measured = -1;
    for (const auto& n : s->notes) {
      std::printf("%s: %s\n", n.label.c_str(), n.text.c_str());
      if (n.label == "grid height error (CPU, at the posts)") std::sscanf(n.text.c_str(), "%lf px", &posts);
      const size_t at = n.text.find("(≤ ");
      if (n.label == "height error vs full resolution" && at != std::string::npos)
        std::sscanf(n.text.c_str() + at + std::string("(≤ ").size(), "%lf px", &measured);
    }
    ASSERT_GE(posts, 0) << "the panel shows the grid's height error";
    ASSERT_GE(measured, 0) << "the panel shows the measured height error";
    EXPECT_LE(posts, 1.0);
    EXPECT_LE(measured, 2.0);
  }
}

// A colour image is taken as its Rec.709 luminance, and the panel says so.
TEST_F(HeightMapping, ColourMapUsesItsLuminanceAndSaysSo) {
  const int n = 33;
  std::vector<unsigned char> px;
  auto rgb = [](double u, double v) { return glm::dvec3(u, v, 1 - u); };
  for (int r = 0; r < n; ++r)
    for (int x = 0; x < n; ++x) {
      const glm::dvec3 c = rgb(double(x) / (n - 1), 1 - double(r) / (n - 1));
      for (int k = 0; k < 3; ++k) px.push_back((unsigned char)std::lround(c[k] * 255));
    }
  const std::string path = folder() + "/colour.png";
  writePng(path, n, n, 3, px);
  // the 8-bit channels, as the texture holds them
  const HeightFn luminance = [&](double u, double v) {
    const glm::dvec3 c = glm::round(rgb(u, v) * 255.0) / 255.0;
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
  };
  const Shown s = show(topView({"heightmap=" + path, "grid=33"}), 128, 128);
  bool said = false;
  for (const auto& note : s.notes) said |= note.warning && note.text.find("Rec.709 luminance") != std::string::npos;
  EXPECT_TRUE(said);
  const Comparison c = compareHeight(s.r, [&](glm::dvec2 uv) { return gridSurface(luminance, n, n, 0.2, uv); });
  ASSERT_GT(c.covered, s.r.pixels() / 2);
  EXPECT_LT(c.maxAbs, 1e-5);  // float32 luminance and interpolation
}

TEST_F(HeightMapping, BadMapsGiveClearMessages) {
  const std::string one = writeMap("one", 1, 1, ramp), thin = writeMap("thin", 7, 1, ramp);
  EXPECT_NE(inputError({"heightmap=" + one}).find("1x1 map has no relief"), std::string::npos);
  EXPECT_NE(inputError({"heightmap=" + one}).find("at least 2x2"), std::string::npos);
  EXPECT_NE(inputError({"heightmap=" + thin}).find("7x1"), std::string::npos);
  EXPECT_NE(inputError({"grid=1"}).find("grid=1"), std::string::npos);

  GLint maxSize = 0;
  Headless::get();
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  const std::string wide = writeMap("wide", maxSize + 1, 2, ramp);  // 2 rows, ~130 KB
  // refused from its header when it is over the reader's 16384 px a side (llvmpipe's maximum), else by
  // the texture
  const std::string tooWide = inputError({"heightmap=" + wide});
  EXPECT_TRUE(tooWide.find(maxSize + 1 > kMaxImageSide ? "px a side" : "exceeds GL_MAX_TEXTURE_SIZE") != std::string::npos)
      << tooWide;

  // the command line: exit status 2 and the message
  const std::string log = folder() + "/one.log";
  const std::string cmd = std::string(CGLAB_BINARY) + " render 10.5 --size 16x16 --set heightmap=" + one + " -o " +
                          folder() + "/one_out 2> " + log;
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("at least 2x2"), std::string::npos) << text;
}

// The DEM's npz becomes a 16-bit PNG in the cache: 403×344 posts, 236..1076 m mapped to 0..1.
TEST_F(HeightMapping, DemIsConvertedToA16BitHeightMap) {
  const std::string png = resolveImage("heightmap", "terrain_dem");
  const Image img = readImage(png);
  EXPECT_EQ(img.width, 403);
  EXPECT_EQ(img.height, 344);
  EXPECT_EQ(img.channels, 1);
  EXPECT_EQ(img.bits, 16);
  EXPECT_EQ(img.meta.at("cglab.height.min"), "236");
  EXPECT_EQ(img.meta.at("cglab.height.max"), "1076");
  const auto [lo, hi] = std::minmax_element(img.pixels.begin(), img.pixels.end());
  EXPECT_EQ(*lo, 0.0f);
  EXPECT_EQ(*hi, 1.0f);
  EXPECT_NEAR(img.pixels[0], (483.0 - 236) / 840, 0.5 / 65535);  // the archive's first elevation, 483 m
}

// A tiny in-range height_scale: 1/relief would overflow float (0·inf = NaN in the error view and "nan %" in
// the panel). The error is not measured there, the panel says so, and every pixel stays finite.
TEST_F(HeightMapping, TinyReliefIsNotMeasuredAndNothingIsNaN) {
  for (const char* scale : {"height_scale=1e-40", "height_scale=-1e-40", "height_scale=1e-30", "height_scale=0"}) {
    SCOPED_TRACE(scale);
    for (const char* view : {"view=height_error", "view=normal_error", "view=shaded"}) {
      SCOPED_TRACE(view);
      const Shown s = show({scale, view}, 64, 64);  // show() measures the frame
      EXPECT_TRUE(allFinite(s.r.color));
      for (const auto& [name, data] : s.r.aovs) EXPECT_TRUE(allFinite(data)) << name;
      bool said = false;
      for (const auto& n : s.notes) {
        EXPECT_EQ(n.text.find("nan"), std::string::npos) << n.label << ": " << n.text;
        said |= n.text.find("not measured: the relief") != std::string::npos;
      }
      EXPECT_TRUE(said);
    }
  }
}
