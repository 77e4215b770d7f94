// Wavefront OBJ meshes (through Debian's tinyobjloader), with only the attributes asked for.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/scene/geometry.h"

namespace cglab {

struct ObjMesh {
  MeshData mesh;
  std::vector<uint32_t> faceSizes;     // corners of each face of the file, in file order
  std::vector<uint32_t> cornerVertex;  // the vertex of `mesh` each file corner became, face by face
};

// Reads `path`: faces in file order, each polygon cut into a fan of triangles (0, k, k+1) around its first
// corner. Corners without a normal get the angle-weighted smooth normal of their position; Tangent builds
// tangents with generateTangents. Throws InputError for a file that cannot be read, bad indices, no faces,
// or no texture coordinates when UV or Tangent is asked.
ObjMesh loadObjMesh(const std::string& path, unsigned attrs);
MeshData loadObj(const std::string& path, unsigned attrs);

}  // namespace cglab
