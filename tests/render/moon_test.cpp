// Step 10.3, the moon: mirror-image lighting from the left and the right, the normal map's effect explained
// pixel by pixel from the AOVs, the u seam (no wrong mip level, from both pixel parities), the silhouette
// error the panel reports, the derived normal map, and the clear errors for broken assets.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include "chapters/10_surface_detail/tangent_frames.h"
#include "common/assets/assets.h"
#include "common/gl/context.h"
#include "common/image/normalmap.h"
#include "common/measure/silhouette.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;
namespace fs = std::filesystem;

namespace {

// Every render test also asserts that KHR_debug saw no GL error.
class MoonTest : public ::testing::Test {
 protected:
  void SetUp() override { errors = gl::debugErrorCount(); }
  void TearDown() override { EXPECT_EQ(gl::debugErrorCount(), errors) << gl::lastDebugError(); }
  int errors = 0;
};

// A test's own empty folder (CTest runs the tests in parallel).
fs::path emptyTestDir() {
  const fs::path d = tmpRoot() / "moon" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A height field symmetric under u -> 1 - u, the mirror that the view at cam_yaw 90 turns into x -> -x on
// screen: texel i (u = (2i+1)/2N) and texel N-1-i get the same value because each term depends on the odd
// k = 2i+1 only through its distance a to the nearest multiple of 2N, cos(π·j·a/N) = cos(2π·j·u).
// Written as a 16-bit grey texture and the normal map heightToNormals derives from it (wrapped in u).
struct SymmetricMaps {
  std::string texture, normals;
};
const SymmetricMaps& symmetricMaps() {
  static const SymmetricMaps maps = [] {
    const int n = 256, rows = 128;
    Image h;
    h.width = n, h.height = rows, h.channels = 1, h.bits = 16;
    for (int r = 0; r < rows; ++r)
      for (int i = 0; i < n; ++i) {
        const int k = (2 * i + 1) % (2 * n), a = std::min(k, 2 * n - k);
        const double v = 1 - (r + 0.5) / rows;
        h.pixels.push_back(float(0.5 + 0.25 * std::cos(M_PI * 3 * a / n) * std::sin(M_PI * 3 * v) +
                                 0.15 * std::cos(M_PI * 11 * a / n) * std::cos(M_PI * 7 * v)));
      }
    const std::string base = tmpRoot().string() + "/moon_symmetric_" + std::to_string(getpid());
    std::vector<std::uint16_t> grey;
    for (float x : h.pixels) grey.push_back(std::uint16_t(std::lround(x * 65535)));
    writePng16(base + "_height.png", n, rows, 1, grey);
    writePng(base + "_normals.png", n, rows, 3,
             encodeNormalMap(heightToNormals(h, 8.0, SlopeMethod::Central, true), n, rows, 8, NormalConvention::OpenGL));
    return SymmetricMaps{base + "_height.png", base + "_normals.png"};
  }();
  return maps;
}

glm::dvec3 rgb(const Render& r, size_t k) { return {r.color[4 * k], r.color[4 * k + 1], r.color[4 * k + 2]}; }
double maxAbs(const glm::dvec3& d) { return std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}); }

struct MirrorDiff {
  size_t pixels = 0, within = 0;
  double max = 0;
};
// Pixel (x, y) of `a` against pixel (w-1-x, y) of `b`, where both are covered in both renders.
MirrorDiff mirrorDiff(const Render& a, const Render& b, double tolerance) {
  MirrorDiff d;
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x) {
      const size_t k = size_t(y) * a.w + x, m = size_t(y) * a.w + (a.w - 1 - x);
      if (!a.covered(k) || !a.covered(m) || !b.covered(k) || !b.covered(m)) continue;
      const double e = maxAbs(rgb(a, k) - rgb(b, m));
      ++d.pixels, d.within += e <= tolerance, d.max = nanMax(d.max, e);
    }
  return d;
}

}  // namespace

// Light from the left (-60°) and from the right (+60°) give mirror images. What breaks exact symmetry: each
// quad of the sphere is split along one diagonal, which the mirror turns into the other, so the normal,
// tangent and uv interpolated inside a quad differ slightly from their mirror's (most under the specular
// highlight, pow(·, 153.6)); the 8-bit map's rounding ties; raster ties on the silhouette (pixels covered
// on one side only are left out). Mip chains are off: llvmpipe takes a quad's mip level from coarse
// derivatives (dFdy from its left column, which the mirror swaps for the right one), and near the poles
// that alone put 0.5 % of the pixels beyond 2/255. Measured without: 2 or 3 of 7128 pixels beyond 2/255 (max
// 0.037, in the highlight); 99.9 % within 2/255 bounds it.
TEST_F(MoonTest, LightFromTheLeftAndTheRightGiveMirrorImages) {
  const SymmetricMaps& maps = symmetricMaps();
  for (const char* mode : {"mode=both", "mode=normal_map", "mode=texture"}) {
    SCOPED_TRACE(mode);
    const std::vector<std::string> base = {mode, "texture=" + maps.texture, "normal_map=" + maps.normals,
                                           "mipmaps=false"};
    std::vector<std::string> left = base, right = base;
    left.push_back("light=-60");
    right.push_back("light=60");
    const Render l = renderStep("10.3", left, 160, 120), r = renderStep("10.3", right, 160, 120);
    const MirrorDiff d = mirrorDiff(l, r, 2.0 / 255);
    std::printf("%s: %zu of %zu pixels within 2/255, max %.4f\n", mode, d.within, d.pixels, d.max);
    ASSERT_GT(d.pixels, size_t(l.pixels() / 4));
    EXPECT_GE(double(d.within), 0.999 * double(d.pixels)) << "max " << d.max;
    // the control: a render lit from one side is far from its own mirror image
    EXPECT_LT(double(mirrorDiff(l, l, 2.0 / 255).within), 0.5 * double(d.pixels));
  }
}

namespace {

// Smooth maps asymmetric under u -> -u and v -> 1 - v, so that a flipped coordinate shows, periodic in u: a
// colour texture of 64×32 texels (magnified on the 160×120 frame's sphere) and a normal map of 512×256
// (minified), both 16-bit (sampled as float, not through llvmpipe's 8-bit filter). Read back as the GPU reads them.
struct SmoothMaps {
  std::string texture, normals;
  Image textureImage, normalsImage;
};
const SmoothMaps& smoothMaps() {
  static const SmoothMaps maps = [] {
    auto write = [](const std::string& name, int w, int h, auto texel) {
      std::vector<std::uint16_t> texels;
      for (int r = 0; r < h; ++r)
        for (int i = 0; i < w; ++i) {
          const glm::dvec3 c = texel(2 * M_PI * (i + 0.5) / w, 1 - (r + 0.5) / h);  // (2πu, v); row 0 is v = 1
          for (int k = 0; k < 3; ++k) texels.push_back(std::uint16_t(std::lround(std::clamp(c[k], 0.0, 1.0) * 65535)));
        }
      const std::string path = tmpRoot().string() + "/moon_smooth_" + name + "_" + std::to_string(getpid()) + ".png";
      writePng16(path, w, h, 3, texels);
      return path;
    };
    const std::string texture = write("texture", 64, 32, [](double a, double v) {
      return glm::dvec3(0.5 + 0.4 * std::sin(a + 0.5), 0.2 + 0.7 * v, 0.5 + 0.3 * std::cos(2 * a + 3 * v));
    });
    const std::string normals = write("normals", 512, 256, [](double a, double v) {
      const glm::dvec3 n(0.6 * std::sin(2 * a + 1) * std::sin(M_PI * v), 0.6 * std::cos(a) * (v - 0.3), 1);
      return (glm::normalize(n) + 1.0) / 2.0;
    });
    return SmoothMaps{texture, normals, readImage(texture), readImage(normals)};
  }();
  return maps;
}

// GL_LINEAR on level 0: u wraps, v clamps at the poles (the moon's samplers); image row 0 is v = 1.
glm::dvec3 bilinear(const Image& map, const glm::dvec2& uv) {
  const double x = uv.x * map.width - 0.5, y = (1 - uv.y) * map.height - 0.5;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int xi, int yi) {
    xi = ((xi % map.width) + map.width) % map.width, yi = std::clamp(yi, 0, map.height - 1);
    const float* p = &map.pixels[(size_t(yi) * map.width + xi) * map.channels];
    return glm::dvec3(p[0], p[1], p[2]);
  };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

// The sphere's uv at object-space point p: x = −r cos 2πu, z = r sin 2πu, y = −cos πv (geometry.cpp's loop).
glm::dvec2 sphereUv(const glm::dvec3& p) {
  const double u = std::atan2(p.z, -p.x) / (2 * M_PI);
  return {u - std::floor(u), std::acos(std::clamp(-p.y / glm::length(p), -1.0, 1.0)) / M_PI};
}

// The lecture's TBN frame of the sphere at pixel k, in camera space: T = cross(Y, P) (exact, the sphere's
// dP/du direction) turned by the view, N the normalized geonormal, T made orthogonal to N, B = w·cross(N, T)
// with w = +1 (calc_new_normal.glsl's handedness w; the sphere's uvs are unmirrored).
glm::dmat3 sphereTbn(const Render& r, size_t k, const glm::dmat3& view) {
  const glm::dvec3 n = glm::normalize(r.at("geonormal", k));
  glm::dvec3 t = glm::normalize(view * glm::cross(glm::dvec3(0, 1, 0), r.at("position", k)));
  t = glm::normalize(t - glm::dot(t, n) * n);
  return {t, glm::cross(n, t), n};
}

glm::dmat3 viewRotation(const std::vector<std::string>& sets, const Render& r) {
  return glm::dmat3(glm::mat3(orbitCamera(prepare("10.3", sets).params, float(r.w) / float(r.h)).view));
}

glm::dvec3 lightEye(const ParamSet& p) {  // moon.cpp: 5 units from the centre, in the view's horizontal plane
  const double angle = glm::radians(p.f("light"));
  return glm::dvec3(0, 0, -p.f("cam_distance")) + 5.0 * glm::dvec3(std::sin(angle), 0, std::cos(angle));
}

}  // namespace

// normal = normalize(TBN · (2·texel − 1)) with the sphere's exact TBN frame and the texel sampled bilinearly
// on the CPU at the uv of the position (no mip chain: the GPU reads level 0 too), for the vertex uv and both
// per-pixel ones. What bounds 0.2°: the vertex uv is interpolated where sphereUv is exact (up to 2e-4 apart
// at prec 64), the texels are the same 16-bit ones, the interpolated `linear` tangent is cross(Y, P) exactly
// (it is linear in P). Measured: max 0.062° for the vertex uv, 0.015° per pixel.
TEST_F(MoonTest, NormalIsTheSphereTbnTimesTheMap) {
  const SmoothMaps& maps = smoothMaps();
  for (const char* uv : {"uv=vertex", "uv=per_pixel", "uv=tarini"}) {
    SCOPED_TRACE(uv);
    const std::vector<std::string> sets = {"mode=normal_map", uv, "normal_map=" + maps.normals, "mipmaps=false"};
    const Render r = renderStep("10.3", sets, 160, 120);
    const glm::dmat3 view = viewRotation(sets, r);
    size_t covered = 0;
    double worst = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (!r.covered(k)) continue;
      const glm::dvec3 n = bilinear(maps.normalsImage, sphereUv(r.at("position", k))) * 2.0 - 1.0;
      const double e = angleDeg(r.at("normal", k), sphereTbn(r, k, view) * n);
      worst = nanMax(worst, e);
      ++covered;
    }
    std::printf("%s: %zu pixels, max %.4f°\n", uv, covered, worst);
    ASSERT_GT(covered, r.pixels() / 4);  // the sphere covers 37 % of the frame
    EXPECT_LT(worst, 0.3);
  }
}

// The lecture's blend per pixel, on the CPU: in modes texture and both colour = g + texel·(max(L·N, 0) +
// pow(max(H·N, 0), 3·51.2)) (light ambient 0, diffuse and specular white: uploadAds; the global ambient g
// untextured), in mode normal_map the silver material's g·ma + md·max(L·N, 0) + ms·pow(max(H·N, 0), 3·51.2).
// texel: bilinear on the CPU at the position's uv; N: the normal AOV (NormalIsTheSphereTbnTimesTheMap pins
// it; in mode texture the normalized geonormal); L and V from the eye position and the light moon.cpp places.
// What bounds 2e-3: the vertex uv against the exact one (2e-4 apart, on a texture changing by up to 2.5 a unit
// of uv), times diffuse + specular up to 2; the rest is float32 against double, ~1e-5 (measured: max 5.0e-4
// textured, 7.9e-6 in mode normal_map).
TEST_F(MoonTest, ColourIsTheLectureBlendOfTexelAndLight) {
  const SmoothMaps& maps = smoothMaps();
  const double ma = 0.1923, md = 0.5075, ms = 0.5083, shininess = 3 * 51.2;  // the textbook's silver
  for (const char* mode : {"mode=texture", "mode=both", "mode=normal_map"}) {
    SCOPED_TRACE(mode);
    const std::vector<std::string> sets = {mode, "texture=" + maps.texture, "normal_map=" + maps.normals,
                                           "mipmaps=false"};
    const Render r = renderStep("10.3", sets, 160, 120);
    const ParamSet p = prepare("10.3", sets).params;
    const double g = p.f("global_ambient");
    const bool textured = std::string(mode) != "mode=normal_map";
    size_t covered = 0, bent = 0;
    double worst = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (!r.covered(k)) continue;
      const glm::dvec3 n = r.at("normal", k), pos = r.at("eyepos", k);
      if (std::string(mode) == "mode=texture") {
        ASSERT_LT(angleDeg(n, r.at("geonormal", k)), 1e-3) << "mode texture shades with the interpolated normal";
      }
      const glm::dvec3 L = glm::normalize(lightEye(p) - pos), H = glm::normalize(L + glm::normalize(-pos));
      const double diffuse = std::max(glm::dot(L, n), 0.0), specular = std::pow(std::max(glm::dot(H, n), 0.0), shininess);
      const glm::dvec3 want = textured ? g + bilinear(maps.textureImage, sphereUv(r.at("position", k))) * (diffuse + specular)
                                       : glm::dvec3(g * ma + md * diffuse + ms * specular);
      worst = nanMax(worst, maxAbs(rgb(r, k) - want));
      ++covered, bent += angleDeg(n, r.at("geonormal", k)) > 1;
    }
    std::printf("%s: %zu pixels, max %.2e, normal bent > 1° at %zu\n", mode, covered, worst, bent);
    ASSERT_GT(covered, r.pixels() / 4);
    EXPECT_LT(worst, 2e-3);
    // the panel's bend counters: zero without a normal map, up to float32's acos next to 1, whose smallest
    // step acos(1 - 2^-24) is 0.02°; the map bends the normal by more than 1° on most of the sphere
    if (std::string(mode) == "mode=texture") {
      EXPECT_LT(r.counters().mean("bend", "fragments"), 0.05);
    } else {
      EXPECT_GT(bent, covered / 2);
      EXPECT_GT(r.counters().mean("bend", "fragments"), 1.0);
    }
  }
}

// view=lod: each map's mip level over its last, against the level on the CPU, clamp(log2 ρ, 0, last), ρ the
// longer of ∂uv/∂x and ∂uv/∂y in texels, taken as llvmpipe's coarse derivatives are, from a 2×2 quad's first
// pixel to its right and lower neighbours. The seam faces the camera (0.8 px right of the centre line: inside
// 2×2 quads on the equator), where u from the position, unwrapped,
// is as continuous as the vertex uv and Tarini's; the small maps are magnified at the centre (level 0) and
// minified toward the rim. Pixels within 60° of facing the camera: toward the rim the finite differences of
// the curved uv across a quad depart from the facet's derivative (up to 2 levels at the silhouette). What
// bounds 0.5 levels: llvmpipe's derivatives per pixel row and column within the quad and its approximation of
// ρ (measured: max 0.30 levels); magnified pixels read level 0 exactly.
TEST_F(MoonTest, LodViewIsTheClampedLog2OfTheUvFootprint) {
  const SmoothMaps& maps = smoothMaps();
  const Image* images[2] = {&maps.textureImage, &maps.normalsImage};  // red: the texture, green: the normal map
  for (const char* uv : {"uv=vertex", "uv=tarini"}) {
    SCOPED_TRACE(uv);
    const Render r = renderStep("10.3", {uv, "view=lod", "cam_yaw=-89", "texture=" + maps.texture,
                                         "normal_map=" + maps.normals}, 160, 120);
    size_t quads = 0, magnified = 0, minified = 0, seam = 0;
    double worst = 0;
    for (int y = 0; y + 1 < r.h; y += 2)
      for (int x = 0; x + 1 < r.w; x += 2) {
        const size_t k = size_t(y) * r.w + x, quad[4] = {k, k + 1, k + r.w, k + r.w + 1};
        if (!std::all_of(quad, quad + 4, [&](size_t q) { return r.covered(q); })) continue;
        if (glm::dot(glm::normalize(r.at("geonormal", k)), glm::normalize(-r.at("eyepos", k))) < 0.5) continue;
        const glm::dvec2 uv0 = sphereUv(r.at("position", k));
        auto delta = [&](size_t q) {
          const glm::dvec2 d = sphereUv(r.at("position", q)) - uv0;
          return glm::dvec2(std::remainder(d.x, 1.0), d.y);  // u unwrapped across the seam
        };
        const glm::dvec2 dx = delta(k + 1), dy = delta(k + r.w);
        for (int c = 0; c < 2; ++c) {
          const glm::dvec2 size(images[c]->width, images[c]->height);
          const double last = std::floor(std::log2(std::max(size.x, size.y)));
          const double lod = std::log2(std::max(glm::length(dx * size), glm::length(dy * size)));
          for (size_t q : quad) worst = nanMax(worst, std::abs(r.color[4 * q + c] * last - std::clamp(lod, 0.0, last)));
          magnified += lod < -0.5, minified += lod > 0.5;
        }
        ++quads, seam += std::abs(std::remainder(uv0.x, 1.0)) < 0.02;
      }
    std::printf("%s: %zu quads, maps magnified in %zu, minified in %zu, %zu on the seam; max %.3f levels\n", uv, quads,
                magnified, minified, seam, worst);
    ASSERT_GT(quads, r.pixels() / 4 / 5);  // measured: 27 % of the frame's quads
    EXPECT_GT(magnified, quads / 2);
    EXPECT_GT(minified, quads / 4);
    EXPECT_GT(seam, quads / 10);
    EXPECT_LT(worst, 0.5);
  }
}

// The sphere duplicates its seam vertices: j = 0 and j = prec share position, normal and tangent, with
// u = 0 and u = 1, so no triangle interpolates u across the wrap (each spans at most 1/prec in u).
TEST_F(MoonTest, SeamVerticesAreDuplicatedAndNoTriangleCrossesTheWrap) {
  const int prec = 72;
  const MeshData m = sphereWithTangents(prec, "linear");
  for (int i = 0; i <= prec; ++i) {
    const size_t first = size_t(i) * (prec + 1), last = first + prec;
    EXPECT_LT(glm::distance(m.positions[first], m.positions[last]), 1e-6f);
    EXPECT_LT(glm::distance(m.normals[first], m.normals[last]), 1e-6f);
    EXPECT_LT(glm::distance(m.tangents[first], m.tangents[last]), 1e-6f);
    EXPECT_EQ(m.uvs[first].x, 0.0f);
    EXPECT_EQ(m.uvs[last].x, 1.0f);
  }
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const float u0 = m.uvs[m.indices[t]].x, u1 = m.uvs[m.indices[t + 1]].x, u2 = m.uvs[m.indices[t + 2]].x;
    ASSERT_LE(std::max({u0, u1, u2}) - std::min({u0, u1, u2}), 1.0f / prec + 1e-6f);
  }
}

namespace {

int mipLevels(const std::string& asset) {
  auto in = OIIO::ImageInput::open(resolveInput("test", asset));
  const int side = std::max(in->spec().width, in->spec().height);
  return 1 + int(std::floor(std::log2(side)));
}

// The seam meridian (u = 0, x < 0, z = 0) faces the camera at cam_yaw -90 and crosses the equator at the
// frame's centre line, x = w/2, a boundary between 2x2 quads. The yaw that moves it by `px` pixels there.
double seamYaw(double px, int w, int h) {
  auto seamX = [&](double yaw) {
    const PreparedStep s = prepare("10.3", {"cam_yaw=" + std::to_string(yaw)});
    const Camera c = orbitCamera(s.params, float(w) / float(h));
    const glm::vec4 clip = c.proj * c.view * glm::vec4(-1, 0, 0, 1);
    return (clip.x / clip.w + 1) / 2 * w;
  };
  const double slope = (seamX(-89.9) - seamX(-90.1)) / 0.2;
  return -90 + (w / 2.0 + px - seamX(-90)) / slope;
}

// Per parity of the wrap's column: inside a 2x2 quad [0] or between two [1], counted in quads' row pairs.
struct SeamRows {
  size_t rows[2] = {};
  double maxExcess[2] = {};  // the largest mip-level excess on the seam's pixels over their neighbours'
};

// The column c of row y where the wrap lies between c and c+1: the object-space z changes sign there on the
// seam's side (x < 0), near the equator (|y| < 0.8, away from the poles' own minification); -1 if none.
int wrapColumn(const Render& r, int y) {
  for (int x = 3; x + 4 < r.w; ++x) {
    const size_t k = size_t(y) * r.w + x;
    const glm::dvec3 p = r.at("position", k), q = r.at("position", k + 1);
    if (r.covered(k) && r.covered(k + 1) && p.x < 0 && std::abs(p.y) < 0.8 && (p.z < 0) != (q.z < 0)) return x;
  }
  return -1;
}

// view=lod gives each map's mip level over its last level. A quad's level comes from derivatives across the
// whole quad, so its two rows are classified together: the wrap inside the quad in both rows (even c), or
// between quads in both (odd c); rows of mixed parity are left out. The excess is the level at c and c+1 over
// the mean of the levels two and three columns away on either side.
SeamRows seamRows(const Render& r, double textureLevels, double normalLevels) {
  SeamRows s;
  for (int y = 0; y + 1 < r.h; y += 2) {
    const int c0 = wrapColumn(r, y), c1 = wrapColumn(r, y + 1);
    if (c0 < 0 || c1 < 0 || c0 % 2 != c1 % 2) continue;
    const int parity = c0 % 2;
    s.rows[parity] += 2;
    for (const auto& [row, x] : {std::pair{y, c0}, std::pair{y + 1, c1}})
      for (int channel = 0; channel < 2; ++channel) {
        const double levels = channel == 0 ? textureLevels : normalLevels;
        auto level = [&, row = row](int xx) { return r.color[4 * (size_t(row) * r.w + xx) + channel] * levels; };
        const double around = (level(x - 3) + level(x - 2) + level(x + 3) + level(x + 4)) / 4;
        s.maxExcess[parity] = std::max({s.maxExcess[parity], level(x) - around, level(x + 1) - around});
      }
  }
  return s;
}

}  // namespace

// docs/architecture.md: a u that jumps 1 -> 0 inside a 2x2 quad makes that quad read the smallest mip, a 2-pixel
// line. Two views half a pixel apart put the seam at x = w/2 + 0.25 (between quads on the equator) and
// w/2 + 0.75 (inside one; off the equator the meridian bends back toward w/2, between quads again). Per-pixel
// u without the fix shows the line exactly on the in-quad rows: the measurement sees it when it is there.
// The vertex uv (seam duplicated) and Tarini's per-pixel u show none on any row. Measured: 76 rows in a quad
// and 96 between; excess 0.00 levels for vertex and Tarini, 8.7 for per-pixel u in a quad and 0.00 between;
// half a level separates them with room on both sides.
TEST_F(MoonTest, SeamReadsNoWrongMipLevelFromEitherPixelParity) {
  const int w = 160, h = 120;
  const double texLevels = mipLevels("moon_color") - 1, nmLevels = mipLevels("moon_normals") - 1;
  for (const char* uv : {"uv=vertex", "uv=tarini", "uv=per_pixel"}) {
    SeamRows total;
    for (double px : {0.25, 0.75}) {
      const Render r = renderStep("10.3", {uv, "view=lod", "cam_yaw=" + std::to_string(seamYaw(px, w, h))}, w, h);
      const SeamRows s = seamRows(r, texLevels, nmLevels);
      std::printf("%s seam +%.2f px: %zu rows in a quad (excess %.2f levels), %zu between (%.2f)\n", uv, px, s.rows[0],
                  s.maxExcess[0], s.rows[1], s.maxExcess[1]);
      for (int parity : {0, 1})
        total.rows[parity] += s.rows[parity], total.maxExcess[parity] = std::max(total.maxExcess[parity], s.maxExcess[parity]);
    }
    SCOPED_TRACE(uv);
    EXPECT_GT(total.rows[0], 40u);
    EXPECT_GT(total.rows[1], 40u);
    EXPECT_LT(total.maxExcess[1], 0.5);
    if (std::string(uv) == "uv=per_pixel")
      EXPECT_GT(total.maxExcess[0], 5.0);
    else
      EXPECT_LT(total.maxExcess[0], 0.5);
  }
}

// The panel's silhouette error bounds the real one: at a coarse prec, no pixel centre inside the true
// outline (radius f/√(d²−1) about the frame's centre) is left uncovered deeper than the bound, the deepest
// one comes near it (the bound is reached where a facet's circumcentre lies on the rim; measured at prec 12:
// 3.09 of 4.39 px), and nothing is drawn outside. What bounds the slack: raster coverage is decided at pixel
// centres, exactly.
TEST_F(MoonTest, SilhouetteErrorBoundsTheOutlineAndTheDefaultPrecMeetsHalfAPixel) {
  const int w = 240, h = 240, prec = 12;
  const Render r = renderStep("10.3", {"prec=12", "mode=texture"}, w, h);
  const PreparedStep s = prepare("10.3", {});
  const double d = s.params.f("cam_distance"), f = h / (2 * std::tan(glm::radians(22.5)));
  const double outline = f / std::sqrt(d * d - 1), bound = sphereSilhouetteErrorPx(prec, d, h, 45);
  double deepest = 0, outside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double rad = std::hypot(x + 0.5 - w / 2.0, y + 0.5 - h / 2.0);
      const bool covered = r.covered(size_t(y) * w + x);
      if (!covered && rad < outline) deepest = std::max(deepest, outline - rad);
      if (covered) outside = std::max(outside, rad - outline);
    }
  std::printf("prec %d: bound %.3f px, deepest uncovered %.3f px, covered beyond the outline %.4f px\n", prec, bound,
              deepest, outside);
  EXPECT_LE(deepest, bound + 1e-3);
  EXPECT_GE(deepest, 0.5 * bound);
  EXPECT_LE(outside, 1e-3);
  // the default: the smallest prec in steps of 8 under half a pixel at the window's and the bench's 720 px,
  // and the panel says so
  const double atDefault = sphereSilhouetteErrorPx(s.params.i("prec"), d, 720, 45);
  EXPECT_LT(atDefault, 0.5);
  EXPECT_GT(sphereSilhouetteErrorPx(s.params.i("prec") - 8, d, 720, 45), 0.5) << "a smaller default would do";
  // the notes of a frame 720 px tall (narrow: only its height counts)
  auto step = makeStep("10.3");
  auto silhouetteNote = [&](const std::vector<std::string>& sets) {
    const PreparedStep at = prepare("10.3", sets);
    const auto notes = step->notes(at.params, renderStep("10.3", sets, 16, 720).counters());
    EXPECT_TRUE(!notes.empty() && notes[0].label == "silhouette error");
    EXPECT_NE(notes.at(0).text.find("720 px tall"), std::string::npos) << notes[0].text;
    return notes.at(0);
  };
  EXPECT_FALSE(silhouetteNote({}).warning);
  EXPECT_TRUE(silhouetteNote({"prec=24"}).warning);
  // before any frame there is no picture to measure the outline in, and no line about it
  for (const Note& n : step->notes(s.params, Measured())) EXPECT_NE(n.label, "silhouette error");
}

// lunar_normals_derived is made on first use from the cached lunar_height with `cglab normalmap` at the
// scale of the Moon's real relief: byte for byte what heightToNormals gives, remade when the cached file
// carries another recipe, and never left half-made when its source is broken.
TEST(MoonAssets, DerivedNormalMapIsMadeReproduciblyIntoTheCache) {
  const std::string real = resolveInput("test", "lunar_height");
  const Image height = readImage(real);
  const auto expected = encodeNormalMap(heightToNormals(height, 1.95, SlopeMethod::Central, true), height.width,
                                        height.height, 8, NormalConvention::OpenGL);
  const fs::path dir = emptyTestDir();
  for (const bool stale : {false, true}) {
    const fs::path cache = dir / (stale ? "stale" : "fresh");
    fs::create_directories(cache);
    fs::copy_file(real, cache / "lunar_height.jpg", fs::copy_options::overwrite_existing);
    if (stale) writePng((cache / "lunar_normals_derived.png").string(), 1, 1, 3, {1, 2, 3}, {{"cglab.normalmap.scale", "9"}});
    setenv("CGLAB_ASSETS", cache.c_str(), 1);
    const std::string file = resolveInput("normal_map", "lunar_normals_derived");
    unsetenv("CGLAB_ASSETS");
    EXPECT_EQ(file, (cache / "lunar_normals_derived.png").string());
    const Image made = readImage(file);
    ASSERT_EQ(made.width, height.width);
    ASSERT_EQ(made.pixels.size(), expected.size());
    size_t differ = 0;
    for (size_t k = 0; k < expected.size(); ++k) differ += std::lround(made.pixels[k] * 255) != expected[k];
    EXPECT_EQ(differ, 0u) << (stale ? "stale file not remade" : "");
    EXPECT_EQ(readMetadata(file).at("cglab.normalmap.scale"), "1.95");
    EXPECT_EQ(readMetadata(file).at("cglab.normalmap.wrap"), "u");
  }
  // the same relief as Stellarium's map, which the manifest flips from DirectX: its x and y follow ours
  // (measured correlations 0.73 and 0.84)
  const auto ours = decodeNormalMap(readImage((dir / "fresh" / "lunar_normals_derived.png").string()), NormalConvention::OpenGL);
  const auto theirs = decodeNormalMap(readImage(resolveInput("test", "moon_normals")), NormalConvention::DirectX);
  ASSERT_EQ(ours.size(), theirs.size());
  for (int c = 0; c < 2; ++c) {
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t k = 0; k < ours.size(); ++k)
      sxy += ours[k][c] * theirs[k][c], sxx += ours[k][c] * ours[k][c], syy += theirs[k][c] * theirs[k][c];
    std::printf("correlation of %c with moon_normals: %.3f\n", "xy"[c], sxy / std::sqrt(sxx * syy));
    EXPECT_GT(sxy / std::sqrt(sxx * syy), 0.5);
  }
}

namespace {

// The InputError message of `fn`, "" when it does not throw.
template <class F>
std::string inputError(F&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// A moon asset with the wrong checksum, through the step and through the derived map: one message naming
// the asset and the fix, and nothing written into the cache (no half-made derived map, no temporary). Each
// case draws with a fresh Renderer, whose empty caches look every asset up again.
TEST(MoonAssets, BrokenAssetsStopTheStepWithTheirNameAndTheFix) {
  const fs::path cache = emptyTestDir() / "cache";
  fs::create_directories(cache);
  for (const char* name : {"moon_color.jpg", "moon_normals.png", "lunar_height.jpg"})
    std::ofstream(cache / name) << "not the real file";
  setenv("CGLAB_ASSETS", cache.c_str(), 1);
  const int glErrors = (Headless::get(), gl::debugErrorCount());
  auto drawError = [](const std::vector<std::string>& sets) {
    PreparedStep s = prepare("10.3", sets);
    Renderer fresh;
    gl::Framebuffer fb(32, 24);
    return inputError([&] { fresh.drawFrame(*s.step, s.params, fb); });
  };
  const std::string colour = drawError({"mode=texture"});
  EXPECT_NE(colour.find("texture=moon_color: cached file"), std::string::npos) << colour;
  EXPECT_NE(colour.find("does not match its SHA-256"), std::string::npos) << colour;
  EXPECT_NE(colour.find("run assets/fetch moon_color"), std::string::npos) << colour;
  const std::string normals = drawError({"mode=normal_map"});
  EXPECT_NE(normals.find("normal_map=moon_normals: cached file"), std::string::npos) << normals;
  const std::string derived = drawError({"normal_map=lunar_normals_derived"});
  EXPECT_NE(derived.find("normal_map=lunar_normals_derived: source=lunar_height: cached file"), std::string::npos)
      << derived;
  EXPECT_NE(derived.find("run assets/fetch lunar_height"), std::string::npos) << derived;
  unsetenv("CGLAB_ASSETS");
  EXPECT_EQ(gl::debugErrorCount(), glErrors) << "a throwing draw left GL state behind: " << gl::lastDebugError();
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(cache)) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find("lunar_normals"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 3u) << "only the three broken files: nothing derived, no temporary";
}

// No NaN or inf in any pixel or AOV at either end of every parameter's range and for every choice, nor
// with the light on the surface or the camera inside the moon; the normal stays unit length.
TEST_F(MoonTest, ExtremesOfEveryRangeStayFinite) {
  std::vector<std::vector<std::string>> cases;
  const ParamSet defaults(makeStep("10.3")->params());
  for (const auto& d : defaults.decls()) {
    if (d.type == ParamType::Enum) {
      for (const auto& c : d.choices) cases.push_back({d.name + "=" + c});
    } else if (d.type == ParamType::Vec3) {
      for (double v : {d.min, d.max}) cases.push_back({d.name + "=" + d.format({v, v, v})});
    } else if (!d.isText()) {
      for (double v : {d.min, d.max}) cases.push_back({d.name + "=" + d.format({v, 0, 0})});
    }
  }
  for (const char* uv : {"uv=vertex", "uv=per_pixel", "uv=tarini"}) {
    cases.push_back({uv, "cam_pitch=89", "prec=3"});  // the pole in view: atan(0, 0) guarded
    cases.push_back({uv, "cam_distance=0.2"});        // inside the moon
  }
  for (const auto& c : cases) {
    std::string label;
    for (const auto& s : c) label += s + " ";
    SCOPED_TRACE(label);
    const Render r = renderStep("10.3", c, 48, 36);
    EXPECT_TRUE(allFinite(r.color));
    for (const auto& [name, data] : r.aovs) EXPECT_TRUE(allFinite(data)) << name;
    for (size_t k = 0; k < r.pixels(); ++k)
      if (r.covered(k)) {
        ASSERT_NEAR(glm::length(r.at("normal", k)), 1.0, 1e-4);
      }
  }
}
