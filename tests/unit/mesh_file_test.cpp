// Mesh files: OBJ input errors with line numbers, glTF 2.0 through tinygltf, and Debian's assimp-testmodels
// (real and deliberately broken OBJ and glTF files no one here wrote).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "common/params/params.h"
#include "common/scene/mesh_file.h"
#include "common/scene/obj.h"

#include "tests/support.h"

using namespace cglab;
namespace fs = std::filesystem;

namespace {

constexpr unsigned kAll = Position | Normal | UV | Tangent;
const fs::path kModels = "/usr/share/assimp/models";

std::string writeFile(const std::string& name, const std::string& text) {
  return test::writeScratchFile("mesh_file", name, text);
}

std::string inputError(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// The error for an OBJ whose `line` (1-based) is `bad`, after a valid triangle.
std::string objError(const std::string& bad, unsigned attrs = Position) {
  const std::string file = writeFile("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n" + bad + "\nf 1 2 3\n");
  return inputError([&] { loadObj(file, attrs); });
}

void expectHas(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << text;
}

void requireModels() {
  ASSERT_TRUE(fs::is_directory(kModels)) << kModels << " is missing: install assimp-testmodels (./cglab installs it)";
}

}  // namespace

// Issue 12: each of these was read silently (nan as 0, 1e39 as inf, a zero normal) or reported wrongly
// (index −5 as −1, a two-corner face as "has no faces"); each is now an error naming file, line and fix,
// except the zero normal, which now reads as what it says: no direction, so the computed normal.
TEST(ObjErrors, NanIsNotReadAsZero) {
  const std::string e = objError("v nan 0 0");
  expectHas(e, "bad.obj' line 6: 'nan' is not a finite number");
}

TEST(ObjErrors, AValueBeyondFloatIsNotInfinite) {
  const std::string e = objError("v 1e39 0 0");
  expectHas(e, "line 6: '1e39' is beyond the float range");
}

TEST(ObjErrors, AZeroNormalReadsAsNoNormal) {
  // A triangle in the xy plane wound counter-clockwise about +z: its computed normal is +z; the file's
  // corner 2 names the zero normal, corner 3 the normal (1, 0, 0).
  const std::string file =
      writeFile("zero_vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 1 0 0\nf 1//1 2//1 3//2\n");
  const FileMesh m = loadObjMesh(file, Position | Normal);
  EXPECT_EQ(m.mesh.normals[m.cornerVertex[0]], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.mesh.normals[m.cornerVertex[1]], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.mesh.normals[m.cornerVertex[2]], glm::vec3(1, 0, 0));
}

TEST(ObjErrors, ANegativeIndexIsReportedAsWritten) {
  const std::string file = writeFile("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -5\n");
  expectHas(inputError([&] { loadObj(file, Position); }),
            "neg.obj' line 4: face corner '-5' refers to vertex (v) -5, but 3 come before it");
}

TEST(ObjErrors, ATwoCornerFaceIsNamed) {
  const std::string file = writeFile("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n");
  expectHas(inputError([&] { loadObj(file, Position); }), "two.obj' line 4: a face (f) needs at least 3 corners, this one has 2");
}

TEST(ObjErrors, ShortLinesAndWordsThatAreNoNumbers) {
  expectHas(objError("v 1 2"), "line 6: a vertex (v) needs 3 numbers, this one has 2");
  expectHas(objError("vt abc"), "line 6: 'abc' is not a finite number");
  expectHas(objError("f 1/x 2 3"), "line 6: face corner '1/x' has the index 'x'");
}

// Found by fuzzing (tests/fuzz): a corner "26/" passed our check but tinyobjloader read a vt index that
// does not exist.
TEST(ObjErrors, ACornerEndingInASlashIsNamed) {
  for (const char* corner : {"3/", "3//", "3/1/1/1"}) {
    const std::string file = writeFile("slash.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1 2 ") + corner + "\n");
    expectHas(inputError([&] { loadObj(file, Position); }),
              "line 6: face corner '" + std::string(corner) + "' is not v, v/vt, v//vn or v/vt/vn");
  }
}

// Found by fuzzing: "67#/34" was cut at the # as a comment by our check, but read whole by tinyobjloader.
TEST(ObjErrors, AHashInsideAWordIsNoComment) {
  expectHas(objError("f 1 2 3#/1"), "line 6: face corner '3#/1' has the index '3#'");
  const std::string file = writeFile("comment.obj", "v 0 0 0 # origin\nv 1 0 0\nv 0 1 0\n# a face\nf 1 2 3\n");
  EXPECT_EQ(loadObj(file, Position).indices.size(), 3u);
}

// Found by fuzzing (CI, stop 27): "v\v0 0 0" was a vertex to our check, which parted words at any white
// space, and no line to tinyobjloader, which parts them at spaces and tabs only; a face naming it then
// reached an index tinyobjloader never read. The check now cuts lines and words as tinyobjloader does.
TEST(ObjErrors, LinesAndWordsAreCutAsTinyobjloaderCutsThem) {
  const std::string header = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // no vertex to either reader: the face names one that does not exist
  expectHas(inputError([&] { loadObj(writeFile("vt.obj", header + "v\v1 1 0\nf 1 2 4\n"), Position); }),
            "line 5: face corner '4' refers to vertex (v) 4, but 3 come before it");
  // a lone carriage return ends a line: the vertex after it exists, and so does the face that names it
  const MeshData cr = loadObj(writeFile("cr.obj", header + "# old Mac line ends\rv 1 1 0\rf 2 4 3\r"), Position);
  ASSERT_EQ(cr.indices.size(), 3u);
  EXPECT_EQ(cr.positions[cr.indices[1]], glm::vec3(1, 1, 0));
  // a line ends at its first NUL byte: what follows it on the line is not read
  const std::string nul = header + "v 1 1" + '\0' + " 0\nf 1 2 3\n";
  expectHas(inputError([&] { loadObj(writeFile("nul.obj", nul), Position); }),
            "line 4: a vertex (v) needs 3 numbers, this one has 2");
  // a vertical tab inside an index is part of the word
  expectHas(objError("f 1 2 3\v1"), "line 6: face corner '3\v1' has the index '3\v1'");
}

TEST(ObjErrors, RelativeIndicesCountBackFromTheLastOneRead) {
  const std::string file = writeFile("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -2 -1\n");
  const MeshData m = loadObj(file, Position);
  ASSERT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.positions[m.indices[3]], glm::vec3(1, 0, 0));
  EXPECT_EQ(m.positions[m.indices[5]], glm::vec3(1, 1, 0));
}

// The OBJ files of assimp-testmodels: every one reads, or fails with an InputError naming it.
TEST(ObjFiles, AssimpTestModelsReadOrFailClearly) {
  requireModels();
  size_t read = 0, refused = 0;
  for (const fs::path& dir : {kModels / "OBJ", kModels / "invalid"})
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".obj") continue;
      try {
        const FileMesh m = loadMeshFile(entry.path().string(), Position | Normal);
        EXPECT_GT(m.mesh.indices.size(), 0u) << entry.path();
        ++read;
      } catch (const InputError& e) {
        expectHas(e.what(), entry.path().filename().string());
        ++refused;
      }
    }
  EXPECT_GE(read, 15u);  // the real ones: boxes, cubes, spider, Wuson
  EXPECT_GE(refused, 3u);  // empty, malformed (indices out of range), point and line files
  const std::string malformed = inputError([&] { loadObj((kModels / "invalid/malformed.obj").string(), Position); });
  expectHas(malformed, "come before it");
}

TEST(ObjFiles, TheSpiderGetsValidTangents) {
  requireModels();
  const FileMesh m = loadMeshFile((kModels / "OBJ/spider.obj").string(), kAll);
  ASSERT_EQ(m.mesh.tangents.size(), m.mesh.vertexCount());
  for (const glm::vec4& t : m.mesh.tangents) {
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
    ASSERT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
    ASSERT_TRUE(t.w == 1.0f || t.w == -1.0f);
  }
}

// glTF: our own quad (tests/fuzz/corpus), whose stored tangents are MikkTSpace's: +x, w = +1 once glTF's
// downward v is turned to ours.
TEST(GltfFiles, StoredTangentsOfTheQuadMatchGeneratedOnes) {
  for (const char* name : {"quad_tangents.gltf", "quad_tangents.glb"}) {
    const std::string file = std::string(CGLAB_SOURCE_DIR) + "/tests/fuzz/corpus/gltf/" + name;
    const FileMesh gen = loadMeshFile(file, kAll), stored = loadMeshFile(file, kAll, TangentSource::Stored);
    ASSERT_EQ(gen.faceSizes, (std::vector<uint32_t>{3, 3})) << name;
    ASSERT_EQ(gen.storedTangents.size(), 6u) << name;
    for (size_t c = 0; c < 6; ++c) {
      EXPECT_EQ(gen.mesh.tangents[gen.cornerVertex[c]], glm::vec4(1, 0, 0, 1)) << name << " corner " << c;
      EXPECT_EQ(stored.mesh.tangents[stored.cornerVertex[c]], glm::vec4(1, 0, 0, 1)) << name << " corner " << c;
      EXPECT_EQ(gen.mesh.positions[gen.cornerVertex[c]].z, 0.5f) << "the node's translation";
    }
    EXPECT_EQ(gen.mesh.uvs[gen.cornerVertex[0]], glm::vec2(0, 0)) << "v' = 1 - v";
    const StoredTangentError e = storedTangentError(gen);
    EXPECT_EQ(e.maxDeg, 0.0);
    EXPECT_EQ(e.wMismatches, 0u);
  }
}

TEST(GltfFiles, RealModelsRead) {
  requireModels();
  const FileMesh box = loadMeshFile((kModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf").string(), kAll);
  EXPECT_EQ(box.faceSizes.size(), 12u);
  const FileMesh engine =
      loadMeshFile((kModels / "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb").string(), Position | Normal);
  EXPECT_GT(engine.faceSizes.size(), 100000u);
  // TANGENT, but no uvs to generate them from: the stored ones are kept, unit and w = ±1
  const FileMesh morph = loadMeshFile(
      (kModels / "glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf").string(), Position | Normal);
  ASSERT_EQ(morph.storedTangents.size(), morph.cornerVertex.size());
  for (const glm::vec4& t : morph.storedTangents) {
    ASSERT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-3f);
    ASSERT_TRUE(t.w == 1.0f || t.w == -1.0f);
  }
  const FileMesh coat = loadMeshFile((kModels / "glTF2/ClearCoat-glTF/ClearCoatTest.gltf").string(), Position | UV);
  EXPECT_FALSE(coat.normalTexture.empty());
  EXPECT_TRUE(fs::exists(coat.normalTexture)) << coat.normalTexture;
}

// The deliberately broken glTF files: each is an InputError naming the file and what is wrong.
TEST(GltfFiles, BrokenFilesAreNamedErrors) {
  requireModels();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"IndexOutOfRange/IndexOutOfRange.gltf", "but the primitive has"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "but the primitive has"},
      {"SchemaFailures/sceneWrongType.gltf", "scene must be a non-negative integer, not \"hello\""},
      {"wrongTypes/badArray.gltf", "meshes[0].primitives must be an array"},
      {"wrongTypes/badString.gltf", "must be a string, not 42"},
      {"wrongTypes/badUint.gltf", "index must be a non-negative integer, not -1"},
      {"wrongTypes/badNumber.gltf", "normalTexture.scale must be a number or an array"},
      {"wrongTypes/badObject.gltf", "pbrMetallicRoughness must be an object"},
      {"wrongTypes/badExtension.gltf", "extensions must be an object of extension objects"},
      {"IncorrectVertexArrays/Cube.gltf", "not a multiple of 3"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "is not a finite number"},
      {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", "NORMAL"},
      {"MissingBin/BoxTextured.gltf", "not a valid glTF 2.0"},
      {"RecursiveNodes/RecursiveNodes.gltf", "is its own ancestor"},
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", "draws POINTS, not triangles"},
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf", "draws LINES, not triangles"},
  };
  for (const auto& [name, part] : cases) {
    const std::string file = name;  // clang 14 (the sanitizer build) captures no structured binding
    const std::string e = inputError([&] { loadMeshFile((kModels / "glTF2" / file).string(), Position | Normal); });
    expectHas(e, fs::path(file).filename().string());
    expectHas(e, part);
  }
}

TEST(GltfFiles, TangentsNeedUvsAndStoredTangentsNeedTangents) {
  requireModels();
  const std::string box = (kModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf").string();
  expectHas(inputError([&] { loadMeshFile(box, kAll, TangentSource::Stored); }), "no stored tangents (TANGENT)");
  expectHas(inputError([&] { loadMeshFile(writeFile("a.ply", ""), Position); }), "unknown mesh format '.ply'");
  expectHas(inputError([&] { loadMeshFile(writeFile("a.obj", "v 0 0 0\n"), kAll, TangentSource::Stored); }),
            "an OBJ stores no tangents");
}
