// Meshes from files: Wavefront OBJ (obj.h) and glTF 2.0 (gltf.h), chosen by the file's extension.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/scene/geometry.h"

namespace cglab {

// A mesh as a file holds it, ready to draw, and where the file's corners went.
struct FileMesh {
  MeshData mesh;                          // triangles, with only the attributes asked for
  std::vector<uint32_t> faceSizes;        // corners of each face of the file, in file order
  std::vector<uint32_t> cornerVertex;     // the vertex of `mesh` each file corner became, face by face
  std::vector<glm::vec4> storedTangents;  // the file's own tangents a file corner (glTF TANGENT), else empty
  std::string normalTexture;              // the file's normal map as a file path (glTF), else ""
};

// Where the tangents of a mesh loaded with Tangent come from.
enum class TangentSource { Generated, Stored };

// .obj, .gltf or .glb. Throws InputError for any other extension and for a bad file (the readers say what).
FileMesh loadMeshFile(const std::string& path, unsigned attrs, TangentSource tangents = TangentSource::Generated);

// The largest angle between stored and generated tangents over the file's corners, and how many corners
// disagree on w; both compare where the file stores tangents.
struct StoredTangentError {
  double maxDeg = 0;
  size_t wMismatches = 0;
};
StoredTangentError storedTangentError(const FileMesh& generated);

}  // namespace cglab
