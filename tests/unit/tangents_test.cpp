// Tangent generation against analytic frames, OBJ loading, and `cglab tangents`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <glm/gtc/constants.hpp>
#include <nlohmann/json.hpp>

#include "common/app/tangents_cmd.h"
#include "common/params/params.h"
#include "common/scene/obj.h"
#include "common/scene/tangents.h"
#include "tests/nan_max.h"

using namespace cglab;
using cglab::test::nanMax;
namespace fs = std::filesystem;

namespace {

constexpr unsigned kAll = Position | Normal | UV | Tangent;

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
}

// What every generated frame must be: finite, T unit and in the normal's plane, w = ±1.
void expectValidFrames(const MeshData& m) {
  ASSERT_EQ(m.attrs, kAll);
  ASSERT_EQ(m.tangents.size(), m.vertexCount());
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const glm::dvec4 t = m.tangents[v];
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z)) << "vertex " << v;
    EXPECT_NEAR(glm::length(glm::dvec3(t)), 1.0, 1e-5) << "vertex " << v;
    EXPECT_NEAR(glm::dot(glm::dvec3(t), glm::normalize(glm::dvec3(m.normals[v]))), 0.0, 1e-5) << "vertex " << v;
    EXPECT_TRUE(t.w == 1.0 || t.w == -1.0) << "vertex " << v << " w " << t.w;
  }
}

bool onUSeam(const glm::vec2& uv) { return uv.x == 0.0f || uv.x == 1.0f; }

// Generated against built-in tangents, corner by corner (out.indices[c] is the vertex of input corner c).
// A vertex on the u seam is split there, so it averages the triangles of one side only, whose dP/du chords
// lie half a column off the analytic direction: up to 180°/columns.
void expectMatchesBuilder(const MeshData& built, const MeshData& gen, int columns, double maxDeg, const char* what) {
  ASSERT_EQ(gen.indices.size(), built.indices.size());
  double worst = 0;
  for (size_t c = 0; c < built.indices.size(); ++c) {
    const glm::vec4 want = built.tangents[built.indices[c]], got = gen.tangents[gen.indices[c]];
    EXPECT_EQ(got.w, want.w) << what << " corner " << c;
    const double err = angleDeg(want, got);
    if (onUSeam(gen.uvs[gen.indices[c]]))
      EXPECT_LT(err, 180.0 / columns + 1e-3) << what << " corner " << c;
    else
      worst = nanMax(worst, err);
  }
  EXPECT_LT(worst, maxDeg) << what;
}

// A mesh with normals +y everywhere.
MeshData mesh(std::vector<glm::vec3> positions, std::vector<glm::vec2> uvs, std::vector<uint32_t> indices) {
  MeshData m;
  m.attrs = Position | Normal | UV;
  m.normals.assign(positions.size(), glm::vec3(0, 1, 0));
  m.positions = std::move(positions);
  m.uvs = std::move(uvs);
  m.indices = std::move(indices);
  return m;
}

// An open cylinder of radius 1 and height 1 about y, n columns, outward normals, u around (dP/du along
// (−sin θ, 0, −cos θ) at P = (cos θ, y, −sin θ)), v = y: a right-handed layout, w = −1. With `sharedSeam`
// the last column reuses the first column's vertices (u = 0) instead of duplicates at u = 1.
MeshData cylinder(int n, bool sharedSeam) {
  const int columns = sharedSeam ? n : n + 1;
  std::vector<glm::vec3> p, normals;
  std::vector<glm::vec2> uv;
  for (int row = 0; row < 2; ++row)
    for (int k = 0; k < columns; ++k) {
      const float theta = glm::two_pi<float>() * k / n;
      normals.emplace_back(std::cos(theta), 0, -std::sin(theta));
      p.emplace_back(std::cos(theta), row, -std::sin(theta));
      uv.emplace_back(float(k) / n, row);
    }
  std::vector<uint32_t> idx;
  for (int k = 0; k < n; ++k) {
    const uint32_t a = k, b = (k + 1) % columns, c = a + columns, d = b + columns;
    idx.insert(idx.end(), {a, b, c, b, d, c});
  }
  MeshData m = mesh(p, uv, idx);
  m.normals = normals;
  return m;
}

// A scratch folder of this test's own: ctest runs tests in parallel.
fs::path scratch() {
  const fs::path dir = fs::path(CGLAB_TEST_TMP) / "tangents" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path file = scratch() / name;
  std::ofstream(file) << text;
  return file.string();
}

// A unit quad in the xy plane facing +z, uv = (x, y), as two triangles: T = +x, B = +y, w = −1.
const char* kQuadObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";

std::string inputError(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST(Tangents, SphereTangentsFollowTheLatitudes) {
  const int prec = 48;
  const MeshData in = sphere(prec, kAll);
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  EXPECT_EQ(out.vertexCount(), in.vertexCount());  // the seam and pole duplicates stay, nothing else splits
  // Off the seam, the chords of the columns left and right of a vertex lie half a column to either side and
  // their average cancels the offset: measured 1.3e-5° at prec 48, so 0.01° bounds float rounding.
  double worst = 0;
  for (size_t v = 0; v < out.vertexCount(); ++v) {
    const glm::dvec3 p = out.positions[v];
    EXPECT_EQ(out.tangents[v].w, -1.0f);
    if (std::abs(p.y) > 0.9999) continue;  // the poles: there cross(Y, P) = 0 is no reference
    const double err = angleDeg(out.tangents[v], glm::cross(glm::dvec3(0, 1, 0), p));
    if (onUSeam(out.uvs[v]))
      EXPECT_LT(err, 180.0 / prec) << "vertex " << v;
    else
      worst = nanMax(worst, err);
  }
  EXPECT_LT(worst, 0.01);
}

TEST(Tangents, TorusAndPlaneMatchTheirBuilders) {
  const MeshData torus24 = torus(0.5f, 0.2f, 24, kAll), plane = planeGrid(2.0f, 5, kAll);
  const MeshData torusOut = generateTangents(torus24), planeOut = generateTangents(plane);
  expectValidFrames(torusOut);
  expectValidFrames(planeOut);
  expectMatchesBuilder(torus24, torusOut, 24, 0.01, "torus");  // measured 2.1e-5°, as on the sphere
  expectMatchesBuilder(plane, planeOut, 4, 1e-4, "plane");
  for (const glm::vec4& t : planeOut.tangents) {
    EXPECT_EQ(t, glm::vec4(1, 0, 0, -1));
    // the convention: B = w·cross(T, N) = dP/dv, and v grows towards −z on the grid
    EXPECT_EQ(t.w * glm::cross(glm::vec3(t), glm::vec3(0, 1, 0)), glm::vec3(0, 0, -1));
  }
}

TEST(Tangents, MirroredUvsFlipTheSignAndSplit) {
  // Two quads in the xz plane sharing the edge x = 0; u runs 0 -> 1 -> 0 across them, v grows towards −z.
  const MeshData in = mesh({{-1, 0, 1}, {0, 0, 1}, {1, 0, 1}, {-1, 0, -1}, {0, 0, -1}, {1, 0, -1}},
                           {{0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 1}, {0, 1}},
                           {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4});
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  EXPECT_EQ(out.vertexCount(), 8u);  // the shared edge's two vertices split
  for (size_t c = 0; c < out.indices.size(); ++c) {
    const glm::vec4 t = out.tangents[out.indices[c]];
    EXPECT_EQ(t, c < 6 ? glm::vec4(1, 0, 0, -1) : glm::vec4(-1, 0, 0, 1)) << "corner " << c;
    // on both halves B = w·cross(T, N) is dP/dv
    EXPECT_EQ(t.w * glm::cross(glm::vec3(t), glm::vec3(0, 1, 0)), glm::vec3(0, 0, -1)) << "corner " << c;
  }
  EXPECT_NE(out.indices[1], out.indices[6]);  // input vertex 1, left and right of the mirror
}

// dP/du of the cylinder below at angle θ = 2π·u.
glm::dvec3 cylinderDPdu(double u) {
  const double theta = glm::two_pi<double>() * u;
  return {-std::sin(theta), 0, -std::cos(theta)};
}

TEST(Tangents, SharedSeamIndexIsSplit) {
  // The last column wraps from u = 7/8 back to the first column's vertices at u = 0: its uvs run backwards,
  // mirrored, so both of its edges split (2n + 4 vertices) and its tangents point along −dP/dθ.
  const int n = 8;
  const MeshData out = generateTangents(cylinder(n, true));
  expectValidFrames(out);
  EXPECT_EQ(out.vertexCount(), size_t(2 * n + 4));
  const size_t lastColumn = 6 * (n - 1);
  EXPECT_NE(out.indices[0], out.indices[lastColumn + 1]);  // input vertex 0 from both sides of the seam
  for (size_t c = 0; c < out.indices.size(); ++c) {
    const uint32_t v = out.indices[c];
    const bool mirrored = c >= lastColumn;
    EXPECT_EQ(out.tangents[v].w, mirrored ? 1.0f : -1.0f) << "corner " << c;
    // never averaged across the seam, where the two sides' tangents would cancel
    EXPECT_LT(angleDeg(out.tangents[v], (mirrored ? -1.0 : 1.0) * cylinderDPdu(out.uvs[v].x)), 1e-3) << "corner " << c;
  }
}

TEST(Tangents, UvSeamDuplicatesStaySplit) {
  // A seam vertex sees one column only, whose chord is half a column off dP/du; but on a cylinder that
  // error lies along the normal, and the projection onto the tangent plane removes it exactly.
  const int n = 8;
  const MeshData in = cylinder(n, false);
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  EXPECT_EQ(out.vertexCount(), in.vertexCount());
  for (size_t c = 0; c < out.indices.size(); ++c) {
    const uint32_t v = out.indices[c];
    EXPECT_LT(angleDeg(out.tangents[v], cylinderDPdu(out.uvs[v].x)), 1e-3) << "corner " << c;
    EXPECT_EQ(out.tangents[v].w, -1.0f);
  }
}

TEST(Tangents, EqualCornersAreWeldedInOrderOfFirstAppearance) {
  const MeshData in = mesh({{0, 0, 0}, {0, 0, -1}, {1, 0, 0}, {1, 0, 0}, {0, 0, -1}, {1, 0, -1}},
                           {{0, 0}, {0, 1}, {1, 0}, {1, 0}, {0, 1}, {1, 1}}, {0, 2, 1, 3, 5, 4});
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  EXPECT_EQ(out.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(out.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {1, 0, -1}}));
  for (const glm::vec4& t : out.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, -1));
}

TEST(Tangents, DegenerateTriangleInheritsFromNeighbours) {
  // A quad (T = +x) and a triangle on its edge 0-1 whose third corner repeats corner 1's uv: zero uv area.
  const MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {1, 0, -1}, {0, 0, -1}, {0.5f, 1, 0}},
                           {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 0}}, {0, 1, 2, 0, 2, 3, 0, 4, 1});
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  EXPECT_EQ(out.vertexCount(), 5u);
  EXPECT_EQ(out.indices[6], out.indices[0]);  // joined the quad's vertex groups
  EXPECT_EQ(out.indices[8], out.indices[1]);
  EXPECT_EQ(out.tangents[out.indices[6]], glm::vec4(1, 0, 0, -1));
  EXPECT_EQ(out.tangents[out.indices[8]], glm::vec4(1, 0, 0, -1));
  EXPECT_EQ(out.tangents[out.indices[7]].w, -1.0f);  // no neighbour: some unit perpendicular (checked above)
}

TEST(Tangents, TrianglesWithoutShapeStayFinite) {
  // zero uv area, a zero-length edge, all three corners at one point, and collinear corners
  const MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {2, 0, 0}, {2, 0, 0}, {2, 0, -1},
                            {3, 0, 0}, {3, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}, {6, 0, 0}},
                           {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {1, 0}, {0, 1},
                            {0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0}, {0, 1}},
                           {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  for (const glm::vec4& t : out.tangents) EXPECT_EQ(t.w, -1.0f);
}

TEST(Tangents, RandomSoupGivesValidFrames) {
  // Random triangles over few vertices: repeated indices (zero edges), uvs on a coarse lattice (zero uv
  // areas, mirrors), normals at random angles to the faces.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-1, 1);
  std::uniform_int_distribution<int> lattice(0, 2);
  std::vector<glm::vec3> p, normals;
  std::vector<glm::vec2> uv;
  for (int v = 0; v < 40; ++v) {
    p.emplace_back(coord(rng), coord(rng), coord(rng));
    normals.push_back(glm::normalize(glm::vec3(coord(rng), coord(rng), coord(rng)) + glm::vec3(0, 0, 2)));
    uv.emplace_back(lattice(rng) / 2.0f, lattice(rng) / 2.0f);
  }
  std::uniform_int_distribution<uint32_t> vertex(0, 39);
  std::vector<uint32_t> idx(3 * 500);
  for (uint32_t& i : idx) i = vertex(rng);
  MeshData in = mesh(p, uv, idx);
  in.normals = normals;
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  for (size_t c = 0; c < idx.size(); ++c) {  // every corner keeps its vertex data
    EXPECT_EQ(out.positions[out.indices[c]], p[idx[c]]);
    EXPECT_EQ(out.uvs[out.indices[c]], uv[idx[c]]);
  }
}

TEST(Tangents, NeedsNormalsAndUvs) {
  EXPECT_THROW(generateTangents(sphere(8, Position | Normal)), std::invalid_argument);
  EXPECT_THROW(generateTangents(sphere(8, Position | UV)), std::invalid_argument);
}

TEST(ObjLoader, ReadsFacesInFileOrderAsFans) {
  const std::string file = writeFile("pentagon.obj",
                                     "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nvn 0 0 1\n"
                                     "vt 0 0\nvt 1 0\nvt 1 0.5\nvt 0.5 1\nvt 0 0.5\n"
                                     "f 1/1/1 2/2/1 3/3/1 4/4/1 5/5/1\nf 3/3/1 4/4/1 2/2/1\n");
  const ObjMesh obj = loadObjMesh(file, Position | Normal | UV);
  EXPECT_EQ(obj.faceSizes, (std::vector<uint32_t>{5, 3}));
  EXPECT_EQ(obj.mesh.attrs, Position | Normal | UV);
  EXPECT_EQ(obj.mesh.vertexCount(), 5u);
  EXPECT_EQ(obj.cornerVertex, (std::vector<uint32_t>{0, 1, 2, 3, 4, 2, 3, 1}));
  EXPECT_EQ(obj.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 2, 3, 1}));
  EXPECT_EQ(obj.mesh.positions[3], glm::vec3(1, 2, 0));
  EXPECT_EQ(obj.mesh.uvs[3], glm::vec2(0.5f, 1));
  EXPECT_EQ(obj.mesh.normals[3], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, BuildsOnlyTheAttributesAskedFor) {
  const std::string file = writeFile("quad.obj", kQuadObj);
  const MeshData positions = loadObj(file, Position);
  EXPECT_EQ(positions.attrs, unsigned(Position));
  EXPECT_EQ(positions.vertexCount(), 4u);
  EXPECT_TRUE(positions.normals.empty() && positions.uvs.empty() && positions.tangents.empty());
  const MeshData tangents = loadObj(file, Position | Tangent);
  EXPECT_EQ(tangents.attrs, Position | Tangent);
  EXPECT_TRUE(tangents.normals.empty() && tangents.uvs.empty());
  EXPECT_EQ(tangents.tangents.size(), tangents.vertexCount());
}

TEST(ObjLoader, ComputesAngleWeightedNormalsWhenTheFileHasNone) {
  // A cube of quads: each corner sees three faces at 90° each, however the quads are cut, so its
  // angle-weighted normal is exactly the diagonal.
  const std::string file = writeFile("cube.obj",
                                     "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                                     "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n");
  const MeshData m = loadObj(file, Position | Normal);
  ASSERT_EQ(m.vertexCount(), 8u);
  for (size_t v = 0; v < 8; ++v)
    EXPECT_LT(glm::distance(m.normals[v], m.positions[v] / std::sqrt(3.0f)), 1e-6f) << "vertex " << v;
}

TEST(ObjLoader, TangentsOfAQuadFollowItsUvs) {
  const MeshData m = loadObj(writeFile("quad.obj", kQuadObj), kAll);
  expectValidFrames(m);
  EXPECT_EQ(m.vertexCount(), 4u);
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    EXPECT_EQ(m.normals[v], glm::vec3(0, 0, 1));  // computed: the file has no vn
    EXPECT_EQ(m.tangents[v], glm::vec4(1, 0, 0, -1));
  }
}

TEST(ObjLoader, MissingFileIsAnInputError) {
  const std::string file = (scratch() / "nowhere.obj").string();
  const std::string e = inputError([&] { loadObj(file, Position); });
  EXPECT_NE(e.find("'" + file + "'"), std::string::npos) << e;
  EXPECT_NE(e.find("check the path"), std::string::npos) << e;
}

TEST(ObjLoader, MissingUvsAreAnInputErrorOnlyWhenAskedFor) {
  const std::string file = writeFile("nouv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadObj(file, Position | Normal).vertexCount(), 3u);
  for (unsigned attrs : {Position | UV, Position | Normal | Tangent}) {
    const std::string e = inputError([&] { loadObj(file, attrs); });
    EXPECT_NE(e.find("mesh '" + file + "' has no texture coordinates (vt)"), std::string::npos) << e;
  }
}

TEST(ObjLoader, BadFilesAreInputErrors) {
  const std::string range = writeFile("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_NE(inputError([&] { loadObj(range, Position); }).find("vertex (v) 9 but the file has 3"), std::string::npos);
  const std::string zero = writeFile("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_NE(inputError([&] { loadObj(zero, Position); }).find("is not a valid OBJ"), std::string::npos);
  const std::string empty = writeFile("empty.obj", "v 0 0 0\n");
  EXPECT_NE(inputError([&] { loadObj(empty, Position); }).find("has no faces"), std::string::npos);
}

TEST(TangentsCmd, JsonListsEveryCornerOfATwoTriangleQuad) {
  const std::string file = writeFile("quad.obj", kQuadObj);
  testing::internal::CaptureStdout();
  const int status = runTangentsCmd({file, "--json"});
  const std::string text = testing::internal::GetCapturedStdout();
  EXPECT_EQ(status, 0);
  const auto rows = nlohmann::ordered_json::parse(text);
  const std::vector<std::array<float, 2>> corners = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  ASSERT_EQ(rows.size(), corners.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    EXPECT_EQ(r.begin().key(), "face");
    EXPECT_EQ(r["face"], i / 3);
    EXPECT_EQ(r["corner"], i % 3);
    const auto [x, y] = corners[i];
    EXPECT_EQ(r["position"], nlohmann::ordered_json({x, y, 0.0}));  // uv = (x, y) on this quad
    EXPECT_EQ(r["uv"], nlohmann::ordered_json({x, y}));
    EXPECT_EQ(r["normal"], nlohmann::ordered_json({0.0, 0.0, 1.0}));
    EXPECT_EQ(r["tangent"], nlohmann::ordered_json({1.0, 0.0, 0.0, -1.0}));
  }
}

TEST(TangentsCmd, TableHasAHeaderAndARowPerCorner) {
  const std::string file = writeFile("quad.obj", kQuadObj);
  testing::internal::CaptureStdout();
  runTangentsCmd({file});
  std::istringstream text(testing::internal::GetCapturedStdout());
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0].rfind("face corner", 0), 0u) << lines[0];
  for (size_t i = 2; i < lines.size(); ++i) EXPECT_EQ(lines[i].size(), lines[1].size());  // aligned
  EXPECT_NE(lines[6].find("1.00000   0.00000   0.00000  -1"), std::string::npos) << lines[6];
}

TEST(TangentsCmd, BadArgumentsAreInputErrors) {
  const std::string file = writeFile("quad.obj", kQuadObj);
  EXPECT_THROW(runTangentsCmd({}), InputError);
  EXPECT_THROW(runTangentsCmd({file, file}), InputError);
  EXPECT_THROW(runTangentsCmd({file, "--frobnicate"}), InputError);
  EXPECT_THROW(runTangentsCmd({"--json"}), InputError);
  EXPECT_THROW(runTangentsCmd({(scratch() / "missing.obj").string()}), InputError);
}
