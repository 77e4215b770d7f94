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

#include "common/commands/tangents_cmd.h"
#include "common/params/params.h"
#include "common/scene/obj.h"
#include "common/scene/tangents.h"
#include "common/measure/statistics.h"

#include "tests/support.h"

using namespace cglab;
using cglab::nanMax;
namespace fs = std::filesystem;

namespace {

constexpr unsigned kAll = Position | Normal | UV | Tangent;

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
}

// MikkTSpace's documented answer for a corner no usable triangle reaches: T = +x, w = −1.
const glm::vec4 kUnreached(1, 0, 0, -1);

// What every generated frame must be: finite, T unit and (where some triangle defined it) in the normal's
// plane, w = ±1.
void expectValidFrames(const MeshData& m) {
  ASSERT_EQ(m.attrs, kAll);
  ASSERT_EQ(m.tangents.size(), m.vertexCount());
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const glm::dvec4 t = m.tangents[v];
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z)) << "vertex " << v;
    EXPECT_NEAR(glm::length(glm::dvec3(t)), 1.0, 1e-5) << "vertex " << v;
    if (m.tangents[v] != kUnreached) {
      EXPECT_NEAR(glm::dot(glm::dvec3(t), glm::normalize(glm::dvec3(m.normals[v]))), 0.0, 1e-5) << "vertex " << v;
    }
    EXPECT_TRUE(t.w == 1.0 || t.w == -1.0) << "vertex " << v << " w " << t.w;
  }
}

bool onUSeam(const glm::vec2& uv) { return uv.x == 0.0f || uv.x == 1.0f; }

// Generated against the analytic T = dP/du at each vertex's u, w = +1. A vertex on the u seam is split there,
// so it averages the triangles of one side only, whose dP/du chords lie half a column off the analytic
// direction: up to 180°/columns.
void expectMatchesDPdu(const MeshData& gen, const std::function<glm::dvec3(double)>& dPdu, int columns, double maxDeg,
                       const char* what) {
  double worst = 0;
  for (size_t v = 0; v < gen.vertexCount(); ++v) {
    EXPECT_EQ(gen.tangents[v].w, 1.0f) << what << " vertex " << v;
    const double err = angleDeg(gen.tangents[v], dPdu(gen.uvs[v].x));
    if (onUSeam(gen.uvs[v]))
      EXPECT_LT(err, 180.0 / columns + 1e-3) << what << " vertex " << v;
    else
      worst = nanMax(worst, err);
  }
  EXPECT_LT(worst, maxDeg) << what;
}

// dP/du at θ = 2π·u of the cylinder below and of the torus, whose u runs around the same ring about y.
glm::dvec3 ringDPdu(double u) {
  const double theta = glm::two_pi<double>() * u;
  return {-std::sin(theta), 0, -std::cos(theta)};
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
// (−sin θ, 0, −cos θ) at P = (cos θ, y, −sin θ)), v = y: a right-handed layout, w = +1. With `sharedSeam`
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

fs::path scratch() { return test::scratchDir("tangents"); }
std::string writeFile(const std::string& name, const std::string& text) {
  return test::writeScratchFile("tangents", name, text);
}

// A unit quad in the xy plane facing +z, uv = (x, y), as two triangles: T = +x, B = +y, w = +1.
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
    EXPECT_EQ(out.tangents[v].w, 1.0f);
    if (std::abs(p.y) > 0.9999) continue;  // the poles: there cross(Y, P) = 0 is no reference
    const double err = angleDeg(out.tangents[v], glm::cross(glm::dvec3(0, 1, 0), p));
    if (onUSeam(out.uvs[v]))
      EXPECT_LT(err, 180.0 / prec) << "vertex " << v;
    else
      worst = nanMax(worst, err);
  }
  EXPECT_LT(worst, 0.01);
}

TEST(Tangents, TorusAndPlaneFollowTheirParametrisations) {
  const MeshData torusOut = generateTangents(torus(0.5f, 0.2f, 24, kAll));
  const MeshData planeOut = generateTangents(planeGrid(2.0f, 5, kAll));
  expectValidFrames(torusOut);
  expectValidFrames(planeOut);
  expectMatchesDPdu(torusOut, ringDPdu, 24, 0.01, "torus");  // measured 2.1e-5°, as on the sphere
  for (const glm::vec4& t : planeOut.tangents) {
    EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
    // the convention (glTF, MikkTSpace): B = w·cross(N, T) = dP/dv, and v grows towards −z on the grid
    EXPECT_EQ(t.w * glm::cross(glm::vec3(0, 1, 0), glm::vec3(t)), glm::vec3(0, 0, -1));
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
    EXPECT_EQ(t, c < 6 ? glm::vec4(1, 0, 0, 1) : glm::vec4(-1, 0, 0, -1)) << "corner " << c;
    // on both halves B = w·cross(N, T) is dP/dv
    EXPECT_EQ(t.w * glm::cross(glm::vec3(0, 1, 0), glm::vec3(t)), glm::vec3(0, 0, -1)) << "corner " << c;
  }
  EXPECT_NE(out.indices[1], out.indices[6]);  // input vertex 1, left and right of the mirror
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
    EXPECT_EQ(out.tangents[v].w, mirrored ? -1.0f : 1.0f) << "corner " << c;
    // never averaged across the seam, where the two sides' tangents would cancel
    EXPECT_LT(angleDeg(out.tangents[v], (mirrored ? -1.0 : 1.0) * ringDPdu(out.uvs[v].x)), 1e-3) << "corner " << c;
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
    EXPECT_LT(angleDeg(out.tangents[v], ringDPdu(out.uvs[v].x)), 1e-3) << "corner " << c;
    EXPECT_EQ(out.tangents[v].w, 1.0f);
  }
}

TEST(Tangents, EqualCornersAreWeldedInOrderOfFirstAppearance) {
  const MeshData in = mesh({{0, 0, 0}, {0, 0, -1}, {1, 0, 0}, {1, 0, 0}, {0, 0, -1}, {1, 0, -1}},
                           {{0, 0}, {0, 1}, {1, 0}, {1, 0}, {0, 1}, {1, 1}}, {0, 2, 1, 3, 5, 4});
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  EXPECT_EQ(out.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(out.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {1, 0, -1}}));
  for (const glm::vec4& t : out.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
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
  EXPECT_EQ(out.tangents[out.indices[6]], glm::vec4(1, 0, 0, 1));  // and took their orientation
  EXPECT_EQ(out.tangents[out.indices[8]], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(out.tangents[out.indices[7]], kUnreached);  // no usable triangle at vertex 4
}

TEST(Tangents, TrianglesWithoutShapeGetMikkTSpacesAnswers) {
  // zero uv area, a zero-length edge, all three corners at one point, and collinear corners
  const MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {2, 0, 0}, {2, 0, 0}, {2, 0, -1},
                            {3, 0, 0}, {3, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}, {6, 0, 0}},
                           {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {1, 0}, {0, 1},
                            {0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0}, {0, 1}},
                           {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});
  const MeshData out = generateTangents(in);
  expectValidFrames(out);
  // The first three have no usable uvs or no shape (two corners at one point): MikkTSpace's initial frame.
  for (size_t c = 0; c < 9; ++c) EXPECT_EQ(out.tangents[out.indices[c]], kUnreached) << "corner " << c;
  // Collinear corners with a proper uv triangle are a usable triangle to MikkTSpace: T = dP/du = +x, and
  // the projected corner angles are 0, 180° and 0. The middle corner gets +x; at the ends the weights are
  // zero (MikkTSpace leaves T = 0 there, we a fixed perpendicular: checked by expectValidFrames).
  EXPECT_EQ(out.tangents[out.indices[10]], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(out.tangents[out.indices[9]].w, 1.0f);
  EXPECT_EQ(out.tangents[out.indices[11]].w, 1.0f);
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
  const FileMesh obj = loadObjMesh(file, Position | Normal | UV);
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
    EXPECT_EQ(m.tangents[v], glm::vec4(1, 0, 0, 1));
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
  EXPECT_NE(inputError([&] { loadObj(range, Position); }).find("line 4: face corner '9' refers to vertex (v) 9, but 3 come before it"),
            std::string::npos);
  const std::string zero = writeFile("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_NE(inputError([&] { loadObj(zero, Position); }).find("line 4: face corner '0' has the index '0'"), std::string::npos);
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
    EXPECT_EQ(r["tangent"], nlohmann::ordered_json({1.0, 0.0, 0.0, 1.0}));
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
  EXPECT_NE(lines[6].find("1.00000   0.00000   0.00000  +1"), std::string::npos) << lines[6];
}

TEST(TangentsCmd, BadArgumentsAreInputErrors) {
  const std::string file = writeFile("quad.obj", kQuadObj);
  EXPECT_THROW(runTangentsCmd({}), InputError);
  EXPECT_THROW(runTangentsCmd({file, file}), InputError);
  EXPECT_THROW(runTangentsCmd({file, "--frobnicate"}), InputError);
  EXPECT_THROW(runTangentsCmd({"--json"}), InputError);
  EXPECT_THROW(runTangentsCmd({(scratch() / "missing.obj").string()}), InputError);
}

// ---- MikkTSpace's rules, each on a mesh with a known answer ----

namespace {

// dP/du of a triangle: e1 = du1·T + dv1·B, e2 = du2·T + dv2·B solved for T (unit).
glm::dvec3 dPdu(const MeshData& m, uint32_t a, uint32_t b, uint32_t c) {
  const glm::dvec3 e1 = glm::dvec3(m.positions[b]) - glm::dvec3(m.positions[a]),
                   e2 = glm::dvec3(m.positions[c]) - glm::dvec3(m.positions[a]);
  const glm::dvec2 d1 = glm::dvec2(m.uvs[b]) - glm::dvec2(m.uvs[a]), d2 = glm::dvec2(m.uvs[c]) - glm::dvec2(m.uvs[a]);
  return glm::normalize((d2.y * e1 - d1.y * e2) / (d1.x * d2.y - d2.x * d1.y));
}

// MikkTSpace's answer at vertex `v` averaged over `tris` (each three vertex numbers, v among them): each
// triangle's dP/du projected onto the plane of v's normal, weighted by the angle at v between the triangle's
// two edges projected onto that plane (or, with projectedAngles false, the plain 3-D angle).
glm::dvec4 expected(const MeshData& m, uint32_t v, const std::vector<std::array<uint32_t, 3>>& tris, double w,
                    bool projectedAngles = true) {
  const glm::dvec3 n = glm::normalize(glm::dvec3(m.normals[v])), p = m.positions[v];
  const auto flat = [&](const glm::dvec3& x) { return glm::normalize(x - glm::dot(n, x) * n); };
  glm::dvec3 sum(0.0);
  for (const auto& t : tris) {
    const int k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
    glm::dvec3 a = glm::dvec3(m.positions[t[(k + 1) % 3]]) - p, b = glm::dvec3(m.positions[t[(k + 2) % 3]]) - p;
    if (projectedAngles) a = flat(a), b = flat(b);
    sum += std::acos(glm::dot(glm::normalize(a), glm::normalize(b))) * flat(dPdu(m, t[0], t[1], t[2]));
  }
  return glm::dvec4(glm::normalize(sum), w);
}

// Compares generated tangents with the expected ones, corner by corner, and prints what the issue asks
// to measure: max and 99th percentile of the angle, and on how many corners w agrees.
void expectCorners(const char* mesh, const MeshData& out, const std::vector<uint32_t>& cornerVertex,
                   const std::vector<glm::dvec4>& want, double tolDeg) {
  ASSERT_EQ(cornerVertex.size(), want.size()) << mesh;
  std::vector<double> err;
  size_t wEqual = 0;
  for (size_t c = 0; c < want.size(); ++c) {
    const glm::dvec4 got = out.tangents[cornerVertex[c]];
    err.push_back(angleDeg(got, want[c]));
    wEqual += got.w == want[c].w;
    EXPECT_LT(err.back(), tolDeg) << mesh << " corner " << c;
    EXPECT_EQ(got.w, want[c].w) << mesh << " corner " << c;
  }
  std::vector<double> sorted = err;
  std::sort(sorted.begin(), sorted.end());
  const double p99 = sorted[std::min(sorted.size() - 1, size_t(std::ceil(0.99 * double(sorted.size()))) - 1)];
  std::printf("[ mikktspace ] %-34s max %.2e°  p99 %.2e°  w equal %zu/%zu\n", mesh, sorted.back(), p99, wEqual,
              want.size());
}

// Float rounding of positions and uvs: the generated and the expected tangents agree to about 1e-5°.
constexpr double kTolDeg = 1e-3;

}  // namespace

TEST(MikkTSpace, CornersAreWeightedByProjectedAngles) {
  // Two triangles around vertex 0 with normals +y, the first one steep: at vertex 0 its 3-D angle is 72.5°,
  // its angle projected onto the xz plane 45°; the second one is flat (90° either way).
  MeshData in = mesh({{0, 0, 0}, {1, 3, -1}, {0, 0, -1}, {-1, 0, 0}}, {{0, 0}, {1, 0}, {0, 1}, {-1, 0.3f}},
                     {0, 1, 2, 0, 2, 3});
  const MeshData out = generateTangents(in);
  const std::array<uint32_t, 3> a = {0, 1, 2}, b = {0, 2, 3};
  const std::vector<glm::dvec4> want = {expected(in, 0, {a, b}, 1), expected(in, 1, {a}, 1), expected(in, 2, {a, b}, 1),
                                        expected(in, 0, {a, b}, 1), expected(in, 2, {a, b}, 1), expected(in, 3, {b}, 1)};
  expectCorners("projected angles", out, out.indices, want, kTolDeg);
  // the test tells the two weightings apart: the plain 3-D angles give a tangent degrees away
  EXPECT_GT(angleDeg(expected(in, 0, {a, b}, 1, false), want[0]), 1.0);
}

TEST(MikkTSpace, AnEdgeOfThreeTrianglesJoinsOnlyTheFirstPair) {
  // Edge 0-1 is shared by triangle 0 (running 0 -> 1) and triangles 1 and 2 (both 1 -> 0): MikkTSpace pairs
  // triangle 0 with the first one running the other way; triangle 2 is alone at vertices 0 and 1.
  MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {0.5f, 0.2f, -1}, {0.5f, -0.3f, 1}, {0.4f, 0.8f, 0.8f}},
                     {{0, 0}, {1, 0.5f}, {0.5f, 1}, {0.3f, -1}, {0.8f, -0.7f}}, {0, 1, 2, 1, 0, 3, 1, 0, 4});
  const MeshData out = generateTangents(in);
  const std::array<uint32_t, 3> f0 = {0, 1, 2}, f1 = {1, 0, 3}, f2 = {1, 0, 4};
  const std::vector<glm::dvec4> want = {
      expected(in, 0, {f0, f1}, 1), expected(in, 1, {f0, f1}, 1), expected(in, 2, {f0}, 1),
      expected(in, 1, {f0, f1}, 1), expected(in, 0, {f0, f1}, 1), expected(in, 3, {f1}, 1),
      expected(in, 1, {f2}, 1),     expected(in, 0, {f2}, 1),     expected(in, 4, {f2}, 1)};
  expectCorners("edge shared by three triangles", out, out.indices, want, kTolDeg);
  EXPECT_GT(angleDeg(expected(in, 0, {f0, f1, f2}, 1), want[7]), 1.0);  // averaging all three is far off
}

TEST(MikkTSpace, ABowtieVertexKeepsTwoTangents) {
  // Two triangles that touch at vertex 0 only (same position, normal and uv) share no edge: two groups.
  MeshData in = mesh({{0, 0, 0}, {1, 0, 0.2f}, {0.5f, 0, -1}, {-1, 0, -0.2f}, {-0.4f, 0, 1}},
                     {{0, 0}, {1, 0}, {0.5f, 1}, {-1, 0.2f}, {-0.2f, -1}}, {0, 1, 2, 0, 3, 4});
  const MeshData out = generateTangents(in);
  const std::array<uint32_t, 3> a = {0, 1, 2}, b = {0, 3, 4};
  const std::vector<glm::dvec4> want = {expected(in, 0, {a}, 1), expected(in, 1, {a}, 1), expected(in, 2, {a}, 1),
                                        expected(in, 0, {b}, 1), expected(in, 3, {b}, 1), expected(in, 4, {b}, 1)};
  expectCorners("bowtie vertex", out, out.indices, want, kTolDeg);
  EXPECT_NE(out.indices[0], out.indices[3]);  // one input vertex, two output vertices
  EXPECT_GT(angleDeg(want[0], want[3]), 10.0);
}

TEST(MikkTSpace, TheSignComesFromTheUvWindingNotTheNormals) {
  // A strip of two triangles and a third one wound backwards (its uv area negative), all with normals +y
  // and u = x, v = −z: the backward triangle gets w = −1 and, sharing no edge the other way, its own group.
  MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {1, 0, -1}, {2, 0, 0}},
                     {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}}, {0, 1, 2, 1, 3, 2, 1, 3, 4});
  const MeshData out = generateTangents(in);
  std::vector<glm::dvec4> want(9, glm::dvec4(1, 0, 0, 1));
  for (size_t c = 6; c < 9; ++c) want[c].w = -1;
  expectCorners("backward-wound triangle", out, out.indices, want, kTolDeg);
}

TEST(MikkTSpace, QuadsAreCutAlongTheShorterUvDiagonal) {
  // A square whose uv quad is stretched towards corner 2: the 1-3 diagonal is the shorter one in uv.
  MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {1, 0, -1}, {0, 0, -1}}, {{0, 0}, {1, 0}, {2, 1.2f}, {0, 1}}, {0, 1, 2, 3});
  const TangentMesh out = generateTangents(in, {4});
  ASSERT_EQ(out.mesh.indices.size(), 6u);
  std::vector<glm::vec3> drawn;
  for (uint32_t v : out.mesh.indices) drawn.push_back(out.mesh.positions[v]);
  EXPECT_EQ(drawn, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {1, 0, 0}, {1, 0, -1}, {0, 0, -1}}));
  EXPECT_EQ(triangulateFaces(in, {4}), (std::vector<uint32_t>{0, 1, 3, 1, 2, 3}));
  const std::array<uint32_t, 3> a = {0, 1, 3}, b = {1, 2, 3};
  expectCorners("quad cut along 1-3", out.mesh, out.cornerVertex,
                {expected(in, 0, {a}, 1), expected(in, 1, {a, b}, 1), expected(in, 2, {b}, 1), expected(in, 3, {a, b}, 1)},
                kTolDeg);
}

TEST(MikkTSpace, TheLargerUvHalfOfAQuadDecidesItsSign) {
  // Cut along 0-2; the half (0, 1, 2) has a small negative uv area, the half (0, 2, 3) a larger positive
  // one: MikkTSpace gives the whole quad w = +1 (the first half would say −1 on its own).
  MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {1, 0, -1}, {0, 0, -1}}, {{0, 0}, {1, 0}, {1.2f, -0.1f}, {0, 1}}, {0, 1, 2, 3});
  const TangentMesh out = generateTangents(in, {4});
  const std::array<uint32_t, 3> a = {0, 1, 2}, b = {0, 2, 3};
  expectCorners("quad with a mirrored half", out.mesh, out.cornerVertex,
                {expected(in, 0, {a, b}, 1), expected(in, 1, {a}, 1), expected(in, 2, {a, b}, 1), expected(in, 3, {b}, 1)},
                kTolDeg);
  EXPECT_EQ(generateTangents(mesh(in.positions, in.uvs, {0, 1, 2})).tangents[0].w, -1.0f);  // alone: −1
}

TEST(MikkTSpace, AQuadWithOneDegenerateHalfCopiesTheCornerAtTheSamePlace) {
  // Corners 2 and 3 at one position; the shorter uv diagonal is 1-3, so the half (1, 2, 3) is degenerate
  // and corner 2, in no usable triangle, takes the frame of corner 3 (the usable half's, +x).
  MeshData in = mesh({{0, 0, 0}, {1, 0, 0}, {1, 0, -1}, {1, 0, -1}}, {{0, 0}, {1, 0}, {1, 1}, {0.2f, 1}}, {0, 1, 2, 3});
  const TangentMesh out = generateTangents(in, {4});
  const glm::vec4 t2 = out.mesh.tangents[out.cornerVertex[2]], t3 = out.mesh.tangents[out.cornerVertex[3]];
  EXPECT_EQ(t2, t3);
  EXPECT_EQ(t3, glm::vec4(1, 0, 0, 1));
}

TEST(MikkTSpace, PolygonsAreFansOfTriangleFaces) {
  // A planar hexagon with uvs that are not an affine map of the positions, so each fan triangle has its own
  // dP/du: vertex 0 averages all four, vertex k the two fan triangles it belongs to.
  std::vector<glm::vec3> p;
  std::vector<glm::vec2> uv;
  for (int k = 0; k < 6; ++k) {
    const float a = glm::two_pi<float>() * float(k) / 6;
    p.emplace_back(std::cos(a), 0, -std::sin(a));
    uv.emplace_back(std::cos(a) + 0.1f * float(k * k) / 6, std::sin(a) + 0.05f * float(k));
  }
  MeshData in = mesh(p, uv, {0, 1, 2, 3, 4, 5});
  const TangentMesh out = generateTangents(in, {6});
  std::vector<std::array<uint32_t, 3>> fan;
  for (uint32_t k = 1; k < 5; ++k) fan.push_back({0, k, k + 1});
  std::vector<glm::dvec4> want = {expected(in, 0, fan, 1)};
  for (uint32_t k = 1; k < 6; ++k) {
    std::vector<std::array<uint32_t, 3>> around;
    for (const auto& t : fan)
      if (t[1] == k || t[2] == k) around.push_back(t);
    want.push_back(expected(in, k, around, 1));
  }
  expectCorners("hexagon", out.mesh, out.cornerVertex, want, kTolDeg);
  EXPECT_GT(angleDeg(want[1], want[5]), 1.0);  // the fan triangles do differ
}
