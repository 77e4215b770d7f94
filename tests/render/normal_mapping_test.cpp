// Step 10.2 against references computed on the CPU in double: the exact tangent frames of the sphere, the
// torus, the floor and a mirrored quad, the lecture's calcNewNormal from those frames and the map itself,
// and the lecture's ADS light of the mapped normal.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include "common/gl/context.h"
#include "chapters/10_surface_detail/tangent_frames.h"
#include "common/image/normalmap.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;

namespace {

// A smooth generated normal map (the heights of sin·sin bumps), written once per test process.
const std::string& smoothMap() {
  static const std::string path = [] {
    const int n = 64;
    Image h;
    h.width = h.height = n, h.channels = 1, h.bits = 16;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        h.pixels.push_back(float(0.5 + 0.5 * std::sin(2 * M_PI * x / n) * std::sin(2 * M_PI * y / n)));
    const auto bytes = encodeNormalMap(heightToNormals(h, 6.0, SlopeMethod::Central, true), n, n, 8,
                                       NormalConvention::OpenGL);
    const std::string p = tmpRoot().string() + "/smooth_normals_" + std::to_string(getpid()) + ".png";
    writePng(p, n, n, 3, bytes);
    return p;
  }();
  return path;
}

// The map's value at uv as GL_LINEAR with GL_REPEAT samples it (image row 0 is v = 1), RGB in [0, 1].
glm::dvec3 bilinear(const Image& map, double u, double v) {
  const double x = u * map.width - 0.5, y = (1 - v) * map.height - 0.5;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int xi, int yi) {
    xi = ((xi % map.width) + map.width) % map.width, yi = ((yi % map.height) + map.height) % map.height;
    const float* p = &map.pixels[(size_t(yi) * map.width + xi) * map.channels];
    return glm::dvec3(p[0], p[1], p[2]);
  };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

glm::dmat3 viewRotation(const std::vector<std::string>& sets, int w, int h) {
  const PreparedStep s = prepare("10.2", sets);
  return glm::dmat3(glm::mat3(orbitCamera(s.params, float(w) / float(h)).view));
}

// The exact tangent of the sphere and of the torus: ∂P/∂u is along cross(Y, P) on both (the torus's
// ∂P/∂u = (−sin ring, 0, −cos ring) is cross(Y, radial)); zero on the y axis, where it is undefined.
glm::dvec3 aroundY(const glm::dvec3& p) { return glm::cross(glm::dvec3(0, 1, 0), p); }

struct TangentError {
  double maxDeg = 0, maxCapDeg = 0, maxOutsideDeg = 0;  // overall, in the polar-cap triangles, outside them
  double maxDotN = 0;                                   // largest |T·N̂|: the frame's Gram-Schmidt step
  size_t capPixels = 0, outsidePixels = 0;
};

// The angle between the tangent AOV and the sphere's exact normalize(view·cross(Y, P)) over the covered
// pixels, overall, in the polar-cap triangles (|y| above the first ring, cos(π/prec)) and outside them.
TangentError tangentError(const Render& r, const std::vector<std::string>& sets) {
  const glm::dmat3 view = viewRotation(sets, r.w, r.h);
  const double capY = std::cos(M_PI / prepare("10.2", sets).params.i("prec"));
  TangentError e;
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    const glm::dvec3 p = r.at("position", k), t = r.at("tangent", k);
    e.maxDotN = nanMax(e.maxDotN, std::abs(glm::dot(t, glm::normalize(r.at("geonormal", k)))));
    if (glm::length(aroundY(p)) < 1e-6) continue;  // the pole itself has no tangent
    const double deg = angleDeg(t, view * aroundY(p));
    e.maxDeg = nanMax(e.maxDeg, deg);
    if (std::abs(p.y) > capY)
      e.maxCapDeg = nanMax(e.maxCapDeg, deg), ++e.capPixels;
    else
      e.maxOutsideDeg = nanMax(e.maxOutsideDeg, deg), ++e.outsidePixels;
  }
  return e;
}

const std::vector<std::string> kTopView = {"cam_pitch=75", "prec=48"};  // the north pole in sight

// kTopView with `tangents=mode` and its tangent error, the coverage floors asserted: outside the caps the
// sphere covers 78 % of the frame, the cap triangles (|y| > cos(π/48)) 0.7 % (measured at 200×200).
struct TopView {
  Render render;
  TangentError error;
};
TopView topView(const std::string& mode, int side = 200) {
  std::vector<std::string> sets = kTopView;
  sets.push_back("tangents=" + mode);
  TopView v{renderStep("10.2", sets, side, side), {}};
  v.error = tangentError(v.render, sets);
  EXPECT_GT(v.error.capPixels, v.render.pixels() / 1000) << mode << ": the polar cap must be in view";
  EXPECT_GT(v.error.outsidePixels, v.render.pixels() / 4) << mode << ": the sphere must fill a good part of the frame";
  return v;
}

}  // namespace

// `linear` stores cross(Y, P) unnormalized; linear in P, it interpolates exactly. What bounds 0.05°: the
// float32 interpolation and normalization, ~1e-6 rad, far below it.
TEST(SphereTangents, LinearIsExactEverywhereIncludingThePolarCaps) {
  const TangentError e = topView("linear").error;
  RecordProperty("max_deg", std::to_string(e.maxDeg));
  std::printf("linear: max %.4f°, cap %.4f° over %zu cap pixels, %zu outside\n", e.maxDeg, e.maxCapDeg, e.capPixels,
              e.outsidePixels);
  EXPECT_LT(e.maxDeg, 0.05);
  EXPECT_LT(e.maxCapDeg, 0.05);
}

// The lecture's pole value (0,0,-1) dominates the cap triangles (docs/architecture.md: up to 72° at 256×128);
// assert the error so that the demonstration cannot silently vanish. Outside the caps the lecture's tangent
// is linear's cross(Y, P), exact: the same 0.05° as there (measured 0.0001°; in the caps 176°).
TEST(SphereTangents, LecturePoleValueShowsItsErrorInTheCapsOnly) {
  const TangentError e = topView("lecture").error;
  std::printf("lecture: cap %.4f°, outside %.4f°\n", e.maxCapDeg, e.maxOutsideDeg);
  EXPECT_GT(e.maxCapDeg, 30.0);
  EXPECT_LT(e.maxOutsideDeg, 0.05);
}

// Every mode's frame is finite and orthogonal, T ⊥ N̂ with N̂ the normalized geonormal AOV (the lecture's
// Gram-Schmidt step; 1e-5 bounds the float32 dot product of unit vectors); and each keeps its character.
TEST(SphereTangents, NoModeGivesNaNAndEachKeepsItsCharacter) {
  std::map<std::string, TangentError> err;
  for (const char* mode : {"lecture", "linear", "vertex_normalized", "generated", "derivative"}) {
    const TopView v = topView(mode, 96);
    EXPECT_TRUE(allFinite(v.render.color)) << mode;
    for (const auto& [name, data] : v.render.aovs) EXPECT_TRUE(allFinite(data)) << mode << " " << name;
    EXPECT_LT(v.error.maxDotN, 1e-5) << mode;
    err[mode] = v.error;
  }
  for (const auto& [mode, e] : err)
    std::printf("%-18s max %.3f°  cap %.3f°  outside %.3f°  |T·N| %.2g\n", mode.c_str(), e.maxDeg, e.maxCapDeg,
                e.maxOutsideDeg, e.maxDotN);
  // the per-vertex normalized and generated tangents are close to exact away from the poles
  EXPECT_LT(err["generated"].maxDeg, 10.0);
  EXPECT_GT(err["vertex_normalized"].maxCapDeg, err["linear"].maxCapDeg);
  // The frame from screen derivatives is the flat triangle's: T along its gradient of u, perpendicular to its
  // constant-u edge, a meridian chord: the tangent of that edge's longitude, up to one longitude step 2π/prec
  // from the pixel's, 7.5° at prec 48 (measured 7.30°), far from the 90° of the gradient of v.
  EXPECT_GT(err["derivative"].maxDeg, err["linear"].maxDeg);
  EXPECT_LT(err["derivative"].maxDeg, 7.5);
}

namespace {

// What a mapped normal is compared against: T from the surface's exact ∂P/∂u direction at the object-space
// position, w the sign of B = w·cross(N, T) that makes B follow +∂P/∂v (docs/architecture.md).
struct Surface {
  const char* name;
  std::vector<std::string> sets;
  glm::dvec3 (*tangent)(const glm::dvec3& p);  // object space
  double w;
};

struct FrameAgreement {
  size_t covered = 0, within = 0;              // pixels, and those whose normal is within 1°
  double maxTDeg = 0, maxBDeg = 0, maxLength = 0;  // worst T, B angle; worst | |normal| − 1 |
};

// Per covered pixel, the lecture's calcNewNormal in double from independent parts: N̂ the normalized
// geonormal AOV, T the exact tangent turned to camera space and made perpendicular to N̂, B = w·cross(N̂, T),
// n = 2·texel − 1 sampled on the CPU at the uv AOV; the normal AOV against normalize(T·n.x + B·n.y + N̂·n.z).
FrameAgreement compareFrame(const Surface& s, const Image& map, int w, int h) {
  const Render r = renderStep("10.2", s.sets, w, h);
  const glm::dmat3 view = viewRotation(s.sets, w, h);
  FrameAgreement a;
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    const glm::dvec3 N = glm::normalize(r.at("geonormal", k)), t = view * s.tangent(r.at("position", k));
    if (glm::length(t) < 1e-6) continue;  // a sphere's pole: no tangent
    const glm::dvec3 T = glm::normalize(t - glm::dot(t, N) * N), B = s.w * glm::cross(N, T);
    const glm::dvec3 uv = r.at("uv", k), n = bilinear(map, uv.x, uv.y) * 2.0 - 1.0;
    ++a.covered;
    a.within += angleDeg(r.at("normal", k), T * n.x + B * n.y + N * n.z) <= 1.0;
    a.maxTDeg = nanMax(a.maxTDeg, angleDeg(r.at("tangent", k), T));
    a.maxBDeg = nanMax(a.maxBDeg, angleDeg(r.at("bitangent", k), B));
    a.maxLength = nanMax(a.maxLength, std::abs(glm::length(r.at("normal", k)) - 1));
  }
  return a;
}

// A 2×2 OBJ quad facing +z, corners (−1,−1) (1,−1) (1,1) (−1,1) with the uvs `vt` ("u v" per corner).
std::string objQuad(const std::string& name, const std::array<const char*, 4>& vt) {
  const std::string path = tmpRoot().string() + "/" + name + "_" + std::to_string(getpid()) + ".obj";
  std::ofstream out(path);
  out << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n";
  for (const char* t : vt) out << "vt " << t << "\n";
  out << "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
  return path;
}
// u along +x, v along +y: generated T = +x, w = +1.
std::string plainQuad() { return objQuad("quad", {"0 0", "1 0", "1 1", "0 1"}); }
// Mirrored: u along −x, v along +y, so T = ∂P/∂u = −x and cross(N, T) = −y: w = −1 keeps B = +∂P/∂v = +y.
std::string mirroredQuad() { return objQuad("mirrored_quad", {"1 0", "0 0", "0 1", "1 1"}); }

}  // namespace

// normal = normalize(TBN · (2·texel − 1)) with the TBN of compareFrame, `tangents=linear` (exact on the sphere:
// cross(Y, P) interpolates linearly; the torus's and the floor's own analytic tangents) and the mirrored quad's
// generated w = −1 frame. Every mapped pixel is within 1° except where the GPU's trilinear filtering departs
// from one bilinear sample, where the map is minified near the silhouette (measured: 99.35 % within on the
// torus, 99.91 % on the sphere, 99.98 % on the floor, 100 % on the quad). What bounds 0.2° for T and B: the
// sphere's, the floor's and the quad's are exact to float (measured 0.0001°); the torus's interpolated unit
// tangents weigh a triangle's two rings (7.5° apart) by the barycentrics, its cross(Y, P) at the interpolated
// point by the radius 0.5 + 0.2·cos(tube) as well, which differs between its tube rows (measured 0.099°).
// 1e-5 bounds | |normal| − 1 |: the shader's normalize in float32 (measured 1.5e-7).
TEST(NormalMapping, NormalIsTheExactTbnTimesTheMap) {
  const Image map = readImage(smoothMap());
  const std::string mapSet = "normal_map=" + smoothMap();
  const auto flatX = [](const glm::dvec3&) { return glm::dvec3(1, 0, 0); };
  const auto flatMinusX = [](const glm::dvec3&) { return glm::dvec3(-1, 0, 0); };
  const std::vector<Surface> surfaces = {
      {"sphere", {mapSet, "tile_u=1", "tile_v=1", "tangents=linear", "object=sphere"}, aroundY, 1},
      {"torus", {mapSet, "tile_u=1", "tile_v=1", "tangents=linear", "object=torus"}, aroundY, 1},
      {"floor", {mapSet, "tile_u=1", "tile_v=1", "tangents=linear", "object=floor"}, flatX, 1},  // ∂P/∂v = −z
      {"mirrored quad", {mapSet, "tangents=generated", "mesh=" + mirroredQuad(), "cam_pitch=0"}, flatMinusX, -1},
  };
  for (const Surface& s : surfaces) {
    SCOPED_TRACE(s.name);
    const FrameAgreement a = compareFrame(s, map, 240, 180);
    std::printf("%-13s within %.4f  T %.4f°  B %.4f°  |len-1| %.2g\n", s.name,
                double(a.within) / double(a.covered), a.maxTDeg, a.maxBDeg, a.maxLength);
    ASSERT_GT(a.covered, size_t(240 * 180) / 10) << "the surface must fill a good part of the frame";
    EXPECT_GE(double(a.within), 0.99 * double(a.covered));
    EXPECT_LT(a.maxTDeg, 0.2);
    EXPECT_LT(a.maxBDeg, 0.2);
    EXPECT_LT(a.maxLength, 1e-5);
  }
}

// Why tangent space: a map taken as world-space normals, normal = normalize(view · (2·texel − 1)) on the CPU,
// is what space=world renders on any surface; that equals the tangent-space normal on a wall facing +z (its
// tangent frame is the world's) and not on a floor facing +y. What bounds 1° on 99 %: bilinear(), as above.
TEST(NormalMapping, WorldSpaceMapWorksOnTheWallOnly) {
  const Image map = readImage(smoothMap());
  auto compare = [&](const char* object) {
    SCOPED_TRACE(object);
    const std::vector<std::string> base = {"normal_map=" + smoothMap(), "tile_u=1", "tile_v=1", object};
    std::vector<std::string> world = base;
    world.push_back("space=world");
    const Render t = renderStep("10.2", base, 240, 180), w = renderStep("10.2", world, 240, 180);
    const glm::dmat3 view = viewRotation(world, 240, 180);
    double sum = 0;
    size_t n = 0, within = 0;
    for (size_t k = 0; k < t.pixels(); ++k) {
      if (!t.covered(k) || !w.covered(k)) continue;
      const glm::dvec3 uv = w.at("uv", k), expected = view * (bilinear(map, uv.x, uv.y) * 2.0 - 1.0);
      within += angleDeg(w.at("normal", k), expected) <= 1.0;
      sum += angleDeg(t.at("normal", k), w.at("normal", k)), ++n;
    }
    EXPECT_GT(n, t.pixels() / 10) << "the surface must fill a good part of the frame";
    std::printf("%s: world within %.4f\n", object, double(within) / double(n));
    EXPECT_GE(double(within), 0.99 * double(n));
    return sum / double(n);
  };
  EXPECT_LT(compare("object=wall"), 0.01);
  EXPECT_GT(compare("object=floor"), 45.0);
}

// The picture is the lecture's ADS light of the mapped normal (compareWithLectureAds, tests/support.h). What
// bounds 1e-4: float32 through the highlight, ~1e-5 (measured 1.4e-5).
TEST(NormalMapping, ShadingIsTheLecturesAdsOfTheMappedNormal) {
  const Render r = renderStep("10.2", {}, 160, 120);
  const AdsAgreement a = compareWithLectureAds(r, orbitCamera(prepare("10.2", {}).params, 160.0f / 120.0f));
  std::printf("ads: worst %.3g over %zu pixels, %zu lit\n", a.worst, a.covered, a.lit);
  EXPECT_GT(a.covered, r.pixels() / 10) << "the sphere must fill a good part of the frame";
  EXPECT_GT(a.lit, a.covered / 4) << "the light must reach a good part of it";
  EXPECT_LT(a.worst, 1e-4);
}

// The lecture's B = cross(T, N) is the opposite of B = w·cross(N, T) on unmirrored uvs (w = +1).
TEST(NormalMapping, LectureHandednessFlipsTheBitangent) {
  const Render w = renderStep("10.2", {"handedness=w"}, 80, 60), l = renderStep("10.2", {"handedness=lecture"}, 80, 60);
  size_t covered = 0;
  for (size_t k = 0; k < w.pixels(); ++k)
    if (w.covered(k)) {
      ++covered;
      ASSERT_TRUE(l.covered(k));
      ASSERT_NEAR(glm::dot(w.at("bitangent", k), l.at("bitangent", k)), -1.0, 1e-5);
    }
  EXPECT_GT(covered, w.pixels() / 10) << "the sphere must fill a good part of the frame";
}

TEST(NormalMapping, ExtremesOfEveryRangeStayFinite) {
  std::vector<std::vector<std::string>> cases = rangeEnds("10.2");
  for (const char* mode : {"tangents=lecture", "tangents=linear", "tangents=vertex_normalized", "tangents=generated",
                           "tangents=derivative"}) {
    cases.push_back({mode, "cam_pitch=89", "prec=3"});     // the pole head-on on the coarsest sphere
    cases.push_back({mode, "cam_pitch=-89"});               // the south pole
    cases.push_back({mode, "light_pos=0,1,0"});             // the light on the north pole
    cases.push_back({mode, "object=torus", "tile_u=64", "tile_v=64"});
  }
  expectFiniteEverywhere("10.2", cases);
}

// Any OBJ or glTF mesh with uvs: its tangents are generated (or a glTF's stored ones used), or built from screen
// derivatives, and the TBN frame is orthonormal, T along ∂P/∂u and B along +∂P/∂v (green = +V) whatever the
// uvs' handedness. The glTF quad is tests/fuzz/corpus's (stored tangents +x, w = +1). Seen head-on (cam_pitch=0)
// camera space is the world's.
TEST(NormalMapping, ObjAndGltfMeshesAreMappedWithGeneratedOrStoredTangents) {
  const std::string gltf = std::string(CGLAB_SOURCE_DIR) + "/tests/fuzz/corpus/gltf/quad_tangents.glb";
  struct Case {
    std::string mesh, mode;
    double tx;  // T = (tx, 0, 0)
  };
  const std::vector<Case> cases = {
      {plainQuad(), "generated", 1},     {plainQuad(), "derivative", 1},     {plainQuad(), "lecture", 1},
      {gltf, "generated", 1},            {gltf, "stored", 1},                {mirroredQuad(), "generated", -1},
      {mirroredQuad(), "derivative", -1}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.mesh + " tangents=" + c.mode);
    const Render r = renderStep("10.2", {"mesh=" + c.mesh, "cam_pitch=0", "tangents=" + c.mode}, 96, 72);
    size_t covered = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (!r.covered(k)) continue;
      ++covered;
      const glm::dvec3 t = r.at("tangent", k), b = r.at("bitangent", k), n = glm::normalize(r.at("geonormal", k));
      ASSERT_NEAR(glm::dot(t, n), 0.0, 1e-4);
      ASSERT_NEAR(glm::dot(b, n), 0.0, 1e-4);
      ASSERT_NEAR(glm::dot(t, glm::dvec3(c.tx, 0, 0)), 1.0, 1e-3);  // u runs along tx·x
      ASSERT_NEAR(glm::dot(b, glm::dvec3(0, 1, 0)), 1.0, 1e-3);     // and v along +y (green = +V)
    }
    EXPECT_GT(covered, r.pixels() / 20);
  }
}

namespace {

// A 2×2 quad facing +z with u along +x and v along +y (glTF's v runs down: it stores 1 − v), so the
// generated tangent is +x, w = +1; its stored tangents are `stored` at every corner.
std::string quadWithStoredTangents(const std::string& name, const glm::vec4& stored) {
  const std::string dir = tmpRoot().string() + "/stored_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::vector<float> f = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};  // positions
  for (int k = 0; k < 4; ++k) f.insert(f.end(), {0, 0, 1});         // normals
  f.insert(f.end(), {0, 1, 1, 1, 1, 0, 0, 0});                       // glTF uvs
  for (int k = 0; k < 4; ++k) f.insert(f.end(), {stored.x, stored.y, stored.z, stored.w});
  const std::vector<uint16_t> idx = {0, 1, 2, 0, 2, 3};
  std::ofstream bin(dir + "/" + name + ".bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(f.data()), std::streamsize(f.size() * sizeof(float)));
  bin.write(reinterpret_cast<const char*>(idx.data()), std::streamsize(idx.size() * sizeof(uint16_t)));
  bin.close();
  std::ofstream(dir + "/" + name + ".gltf")
      << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2,"TANGENT":3},"indices":4}]}],)"
      << R"("buffers":[{"uri":")" << name << R"(.bin","byteLength":204}],"bufferViews":[)"
      << R"({"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},)"
      << R"({"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":64},)"
      << R"({"buffer":0,"byteOffset":192,"byteLength":12}],"accessors":[)"
      << R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},)"
      << R"({"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},)"
      << R"({"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},)"
      << R"({"bufferView":3,"componentType":5126,"count":4,"type":"VEC4"},)"
      << R"({"bufferView":4,"componentType":5123,"count":6,"type":"SCALAR"}]})";
  return dir + "/" + name + ".gltf";
}

double maxErrorOnScreen(const std::string& gltf) {
  const Render r = renderStep("10.2", {"mesh=" + gltf, "tangents=stored", "view=tangent_error", "cam_pitch=0"}, 96, 72);
  return r.counters().max("max_error");
}

}  // namespace

// tangents=stored measures the file's tangents against the generated ones on every fragment: 0 where they
// agree, the rotation where they are turned about the normal, 180° where w differs. The tolerance 0.05°
// covers float interpolation and acos near 1 (about 0.02° at float precision).
TEST(NormalMapping, StoredTangentsAreMeasuredAgainstGeneratedOnes) {
  const float c = std::cos(glm::radians(10.0f)), s = std::sin(glm::radians(10.0f));
  EXPECT_LT(maxErrorOnScreen(quadWithStoredTangents("same", {1, 0, 0, 1})), 0.05f);
  EXPECT_NEAR(maxErrorOnScreen(quadWithStoredTangents("turned", {c, s, 0, 1})), 10.0f, 0.05f);
  EXPECT_EQ(maxErrorOnScreen(quadWithStoredTangents("mirrored", {1, 0, 0, -1})), 180.0f);
}

namespace {

// The smooth map's unit normals, as floats (what the 8-bit smoothMap() rounds).
std::vector<glm::vec3> smoothNormals() {
  const Image m = readImage(smoothMap());
  std::vector<glm::vec3> n;
  for (size_t t = 0; t < size_t(m.width) * m.height; ++t)
    n.push_back(glm::normalize(glm::vec3(m.pixels[3 * t], m.pixels[3 * t + 1], m.pixels[3 * t + 2]) * 2.0f - 1.0f));
  return n;
}

// Largest angle between the `normal` AOVs of the floor mapped with `map` and with smoothMap(), over the
// pixels both cover; NaN propagates (a NaN normal makes the result NaN, and the test fail).
double worstAngleAgainstRgb8(const std::string& map, size_t& covered) {
  const std::vector<std::string> base = {"object=floor", "tile_u=1", "tile_v=1", "cam_pitch=35"};
  std::vector<std::string> a = base, b = base;
  a.push_back("normal_map=" + map), b.push_back("normal_map=" + smoothMap());
  const Render ra = renderStep("10.2", a, 120, 90), rb = renderStep("10.2", b, 120, 90);
  double worst = 0;
  covered = 0;
  for (size_t k = 0; k < ra.pixels(); ++k)
    if (ra.covered(k) && rb.covered(k)) {
      ++covered;
      worst = nanMax(worst, angleDeg(ra.at("normal", k), rb.at("normal", k)));
    }
  return worst;
}

}  // namespace

// A two-channel (BC5-style RG) map is a normal map on purpose: z = sqrt(1 - x² - y²) is rebuilt on load.
// What bounds 1°: both maps round x and y to 8 bits (the same bytes); the RGB map's z is rounded too, the
// rebuilt one is not, and these normals tilt at most 17°, far from the horizon where z is ill-conditioned.
TEST(NormalMapInput, TwoChannelMapRendersLikeTheRgbMap) {
  const Image rgb = readImage(smoothMap());
  std::vector<unsigned char> rg;
  for (size_t t = 0; t < size_t(rgb.width) * rgb.height; ++t)
    for (int c = 0; c < 2; ++c) rg.push_back((unsigned char)std::lround(rgb.pixels[3 * t + c] * 255));
  const std::string path = tmpRoot().string() + "/rg_normals_" + std::to_string(getpid()) + ".png";
  writePng(path, rgb.width, rgb.height, 2, rg);
  size_t covered = 0;
  const double worst = worstAngleAgainstRgb8(path, covered);
  EXPECT_GT(covered, 1000u);
  EXPECT_LT(worst, 1.0);
}

// A half-float EXR map holds N itself, signed: it must not be clamped to [0,1] as 16-bit unsigned would.
// What bounds 1°: the reference's 8-bit rounding, at most 0.39° (docs/architecture.md), plus half's 1e-3 rounding.
TEST(NormalMapInput, SignedHalfFloatMapRendersLikeTheRgbMap) {
  const std::vector<glm::vec3> n = smoothNormals();
  const int side = 64;
  std::vector<float> px;
  for (const auto& v : n) px.insert(px.end(), {v.x, v.y, v.z});
  const std::string path = tmpRoot().string() + "/half_normals_" + std::to_string(getpid()) + ".exr";
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, OIIO::ImageSpec(side, side, 3, OIIO::TypeDesc::HALF)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  ASSERT_TRUE(out->close());
  ASSERT_TRUE(readImage(path).floating);
  size_t covered = 0;
  const double worst = worstAngleAgainstRgb8(path, covered);
  EXPECT_GT(covered, 1000u);
  EXPECT_LT(worst, 1.0);
}

// One channel is a height, not a normal: refused with a message that says how to make a normal map.
TEST(NormalMapInput, OneChannelMapIsRefused) {
  const std::string path = tmpRoot().string() + "/grey_" + std::to_string(getpid()) + ".png";
  writePng(path, 8, 8, 1, std::vector<unsigned char>(64, 200));
  const std::map<std::string, std::vector<std::string>> uses = {
      {"10.2", {"normal_map=" + path}}, {"10.3", {"mode=normal_map", "normal_map=" + path}}, {"10.4", {"normal_map=" + path}}};
  for (const auto& [step, sets] : uses) {
    SCOPED_TRACE(step);
    try {
      renderStep(step, sets, 32, 24);
      ADD_FAILURE() << "a one-channel normal map rendered";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("one-channel image is not a normal map"), std::string::npos) << e.what();
    }
  }
}

// `frames`: the segments are drawn where the sphere's frames are. For the vertex that faces the camera most,
// the CPU projects the middle of its T, B and N segments (T from the mesh the step draws, B = w·cross(N, T));
// within a pixel of each the picture is pure red, green and blue. Without `frames` those pixels are shaded.
TEST(NormalMapping, FramesAreDrawnWhereTheTangentFramesAre) {
  const int w = 320, h = 240;
  const std::vector<std::string> sets = {"prec=16", "frames=0.3", "cam_pitch=20"};
  const Render r = renderStep("10.2", sets, w, h), plain = renderStep("10.2", {"prec=16", "cam_pitch=20"}, w, h);
  PreparedStep s = prepare("10.2", sets);
  const Camera cam = orbitCamera(s.params, float(w) / float(h));
  const MeshData m = sphereWithTangents(16, "linear");
  size_t best = 0;
  for (size_t k = 0; k < m.positions.size(); ++k)
    if (glm::dot(m.normals[k], glm::normalize(cam.eye)) > glm::dot(m.normals[best], glm::normalize(cam.eye))) best = k;
  const glm::vec3 P = m.positions[best], N = m.normals[best], T = glm::vec3(m.tangents[best]);
  const glm::vec3 B = m.tangents[best].w * glm::cross(N, T);
  auto colourNear = [&](const Render& img, glm::vec3 dir, int channel) {
    const glm::vec4 clip = cam.proj * cam.view * glm::vec4(P + 0.15f * dir, 1);
    const int x = int((clip.x / clip.w * 0.5f + 0.5f) * w), y = int((0.5f - clip.y / clip.w * 0.5f) * h);
    int found = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const size_t i = 4 * (size_t(y + dy) * w + size_t(x + dx));
        bool pure = img.color[i + channel] > 0.99f;
        for (int c = 0; c < 3; ++c) pure = pure && (c == channel || img.color[i + c] < 0.01f);
        found += pure;
      }
    return found;
  };
  EXPECT_GT(colourNear(r, T, 0), 0) << "no red T segment at its projected middle";
  EXPECT_GT(colourNear(r, B, 1), 0) << "no green B segment";
  EXPECT_GT(colourNear(r, N, 2), 0) << "no blue N segment";
  EXPECT_EQ(colourNear(plain, T, 0) + colourNear(plain, B, 1) + colourNear(plain, N, 2), 0) << "pure colours without frames";
}
