// Wavefront OBJ meshes (through Debian's tinyobjloader), with only the attributes asked for.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/scene/mesh_file.h"

namespace cglab {

// Reads `path`: faces in file order, cut into triangles by triangulateFaces (tangents.h). Corners without
// a normal, or with a zero one, get the angle-weighted smooth normal of their position; Tangent builds
// tangents with generateTangents, quads and polygons as faces. Throws InputError naming the file, the line
// and the fix for a file that cannot be read, a number that is not finite in float, a face of fewer than 3
// corners, an index that does not exist, no faces, or no texture coordinates when UV or Tangent is asked.
FileMesh loadObjMesh(const std::string& path, unsigned attrs);
MeshData loadObj(const std::string& path, unsigned attrs);

}  // namespace cglab
