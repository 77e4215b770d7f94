// Step 10.2 against references computed on the CPU: the sphere's exact tangent frame, and the TBN
// product of the lecture's calcNewNormal evaluated from the AOVs and the map itself.
#include <gtest/gtest.h>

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

// The exact sphere tangent cross(Y, P) in camera space, for the view the step renders with.
glm::dvec3 exactTangent(const glm::dvec3& p, const glm::dmat3& view) {
  return glm::normalize(view * glm::cross(glm::dvec3(0, 1, 0), p));
}

glm::dmat3 viewRotation(const std::vector<std::string>& sets, int w, int h) {
  const PreparedStep s = prepare("10.2", sets);
  return glm::dmat3(glm::mat3(orbitCamera(s.params, float(w) / float(h)).view));
}

struct TangentError {
  double maxDeg = 0, maxCapDeg = 0;
  size_t capPixels = 0;
};

// Largest angle between the tangent AOV and the exact one, overall and in the polar-cap triangles.
TangentError tangentError(const std::vector<std::string>& sets, int w = 200, int h = 200) {
  const Render r = renderStep("10.2", sets, w, h);
  const glm::dmat3 view = viewRotation(sets, w, h);
  const double capY = std::cos(M_PI / 48);
  TangentError e;
  for (size_t k = 0; k < r.pixels(); ++k) {
    if (!r.covered(k)) continue;
    const glm::dvec3 p = r.at("position", k);
    if (glm::length(glm::cross(glm::dvec3(0, 1, 0), p)) < 1e-6) continue;  // the pole itself has no tangent
    const double deg = angleDeg(r.at("tangent", k), exactTangent(p, view));
    e.maxDeg = nanMax(e.maxDeg, deg);
    if (std::abs(p.y) > capY) e.maxCapDeg = nanMax(e.maxCapDeg, deg), ++e.capPixels;
  }
  return e;
}

const std::vector<std::string> kTopView = {"cam_pitch=75", "prec=48"};  // the north pole in sight

}  // namespace

// `linear` stores cross(Y, P) unnormalized; linear in P, it interpolates exactly. What bounds 0.05°: the
// float32 interpolation and normalization, ~1e-6 rad, far below it.
TEST(SphereTangents, LinearIsExactEverywhereIncludingThePolarCaps) {
  std::vector<std::string> sets = kTopView;
  sets.push_back("tangents=linear");
  const TangentError e = tangentError(sets);
  RecordProperty("max_deg", std::to_string(e.maxDeg));
  std::printf("linear: max %.4f°, cap %.4f° over %zu cap pixels\n", e.maxDeg, e.maxCapDeg, e.capPixels);
  EXPECT_LT(e.maxDeg, 0.05);
  EXPECT_LT(e.maxCapDeg, 0.05);
  EXPECT_GT(e.capPixels, 50u) << "the polar cap must be in view";
}

// The lecture's pole value (0,0,-1) dominates the cap triangles (docs/architecture.md: up to 72° at 256×128);
// assert the error so that the demonstration cannot silently vanish, and that it stays in the cap.
TEST(SphereTangents, LecturePoleValueShowsItsError) {
  std::vector<std::string> sets = kTopView;
  sets.push_back("tangents=lecture");
  const TangentError e = tangentError(sets);
  EXPECT_GT(e.capPixels, 50u);
  EXPECT_GT(e.maxCapDeg, 30.0);
  EXPECT_EQ(e.maxDeg, e.maxCapDeg);  // outside the caps the lecture's tangent is the exact one
}

TEST(SphereTangents, NoModeGivesNaNAndEachKeepsItsCharacter) {
  std::map<std::string, TangentError> err;
  for (const char* mode : {"lecture", "linear", "vertex_normalized", "generated", "derivative"}) {
    std::vector<std::string> sets = kTopView;
    sets.push_back(std::string("tangents=") + mode);
    const Render r = renderStep("10.2", sets, 96, 96);
    EXPECT_TRUE(allFinite(r.color)) << mode;
    for (const auto& [name, data] : r.aovs) EXPECT_TRUE(allFinite(data)) << mode << " " << name;
    err[mode] = tangentError(sets, 96, 96);
  }
  // the per-vertex normalized and generated tangents are close to exact away from the poles; the frame
  // from screen derivatives is the flat triangle's, a few degrees off a smooth sphere at prec 48
  for (const auto& [mode, e] : err) std::printf("%-18s max %.3f°  cap %.3f°\n", mode.c_str(), e.maxDeg, e.maxCapDeg);
  EXPECT_LT(err["generated"].maxDeg, 10.0);
  EXPECT_GT(err["derivative"].maxDeg, err["linear"].maxDeg);
  EXPECT_GT(err["vertex_normalized"].maxCapDeg, err["linear"].maxCapDeg);
}

// normal = normalize(TBN · (2·texel − 1)) with T, B, N the tangent, bitangent and normalized geonormal AOVs,
// the texel sampled bilinearly from the map on the CPU at the uv AOV. What bounds 1° on 99 %: the map's
// 8-bit quantization is shared, the GPU's trilinear filtering differs from one bilinear sample only where
// the map is minified (near the silhouette) and the smooth map changes little over a texel.
TEST(NormalMapping, NormalIsTheTbnTimesTheMap) {
  const Image map = readImage(smoothMap());
  auto texel = [&](double u, double v) {  // GL_LINEAR, GL_REPEAT; image row 0 is v = 1
    const double x = u * map.width - 0.5, y = (1 - v) * map.height - 0.5;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto at = [&](int xi, int yi) {
      xi = ((xi % map.width) + map.width) % map.width, yi = ((yi % map.height) + map.height) % map.height;
      const float* p = &map.pixels[(size_t(yi) * map.width + xi) * map.channels];
      return glm::dvec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
  };
  for (const char* object : {"object=sphere", "object=torus", "object=floor"}) {
    SCOPED_TRACE(object);
    const Render r = renderStep("10.2", {"normal_map=" + smoothMap(), "tile_u=1", "tile_v=1", object}, 240, 180);
    size_t covered = 0, within = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (!r.covered(k)) continue;
      const glm::dvec3 uv = r.at("uv", k), n = texel(uv.x, uv.y) * 2.0 - 1.0;
      const glm::dvec3 ref = r.at("tangent", k) * n.x + r.at("bitangent", k) * n.y +
                             glm::normalize(r.at("geonormal", k)) * n.z;
      ++covered;
      within += angleDeg(r.at("normal", k), ref) <= 1.0;
    }
    ASSERT_GT(covered, r.pixels() / 10);
    EXPECT_GE(double(within), 0.99 * covered);
  }
}

// Why tangent space: a map taken as world-space normals is right on a wall facing +z (its tangent frame is
// the world's) and wrong on a floor facing +y, where tangent space stays right.
TEST(NormalMapping, WorldSpaceMapWorksOnTheWallOnly) {
  auto meanAngle = [](const char* object) {
    const std::vector<std::string> base = {"normal_map=" + smoothMap(), object};
    std::vector<std::string> world = base;
    world.push_back("space=world");
    const Render t = renderStep("10.2", base, 120, 90), w = renderStep("10.2", world, 120, 90);
    double sum = 0;
    size_t n = 0;
    for (size_t k = 0; k < t.pixels(); ++k)
      if (t.covered(k)) sum += angleDeg(t.at("normal", k), w.at("normal", k)), ++n;
    return sum / double(n);
  };
  EXPECT_LT(meanAngle("object=wall"), 0.01);
  EXPECT_GT(meanAngle("object=floor"), 45.0);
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

// Any OBJ or glTF mesh with uvs: its tangents are generated (or a glTF's stored ones used), and the TBN
// frame stays orthonormal and finite. The glTF quad is tests/fuzz/corpus's (stored tangents +x, w = +1).
TEST(NormalMapping, ObjAndGltfMeshesAreMappedWithGeneratedOrStoredTangents) {
  const std::string obj = tmpRoot().string() + "/quad_" + std::to_string(getpid()) + ".obj";
  std::ofstream(obj) << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                        "f 1/1/1 2/2/1 3/3/1 4/4/1\n";
  const std::string gltf = std::string(CGLAB_SOURCE_DIR) + "/tests/fuzz/corpus/gltf/quad_tangents.glb";
  for (const std::string& mode : {"mesh=" + obj + " tangents=generated", "mesh=" + obj + " tangents=derivative",
                                  "mesh=" + obj + " tangents=lecture", "mesh=" + gltf + " tangents=generated",
                                  "mesh=" + gltf + " tangents=stored"}) {
    const Render r = renderStep("10.2", {mode.substr(0, mode.find(' ')), "cam_pitch=0", mode.substr(mode.find(' ') + 1)}, 96, 72);
    size_t covered = 0;
    for (size_t k = 0; k < r.pixels(); ++k) {
      if (!r.covered(k)) continue;
      ++covered;
      const glm::dvec3 t = r.at("tangent", k), b = r.at("bitangent", k), n = glm::normalize(r.at("geonormal", k));
      ASSERT_NEAR(glm::dot(t, n), 0.0, 1e-4) << mode;
      ASSERT_NEAR(glm::dot(b, n), 0.0, 1e-4) << mode;
      ASSERT_NEAR(glm::dot(t, glm::dvec3(1, 0, 0)), 1.0, 1e-3) << mode;  // the quad's u runs along +x
      ASSERT_NEAR(glm::dot(b, glm::dvec3(0, 1, 0)), 1.0, 1e-3) << mode;  // and v along +y (green = +V)
    }
    EXPECT_GT(covered, r.pixels() / 20) << mode;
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
      const double d = angleDeg(ra.at("normal", k), rb.at("normal", k));
      if (!(d <= worst)) worst = d;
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
