// Tangent generation for any mesh with normals and uvs, by MikkTSpace's rules (Mikkelsen 2008; the rules of
// the reference mikktspace.c's genTangSpaceDefault), our own code. See tangents.cpp for each rule.
#pragma once

#include <cstdint>
#include <vector>

#include "common/scene/geometry.h"

namespace cglab {

// A mesh of polygon faces with generated tangents, and where each input corner went.
struct TangentMesh {
  MeshData mesh;                       // triangles with Position|Normal|UV|Tangent
  std::vector<uint32_t> cornerVertex;  // the vertex of `mesh` each input corner became
};

// `in.indices` lists polygon faces one after another, faceSizes[f] corners each (at least 3). Triangles and
// quads are MikkTSpace faces (a quad cut along its shorter uv diagonal, see triangulateFaces); a larger
// polygon is a fan of triangles (0, k, k+1), each of them its own face. Tangents follow geometry.h's (and
// glTF's) convention B = w·cross(N, T). Equal corners (position, normal, uv and tangent) become one vertex,
// numbered in order of first appearance; the triangles keep the faces' order. Ignores `in.tangents`.
// Throws std::invalid_argument when `in` lacks normals or uvs, or its indices do not fit.
TangentMesh generateTangents(const MeshData& in, const std::vector<uint32_t>& faceSizes);
// A triangle mesh: the same, and out.indices[c] is the vertex of input corner c.
MeshData generateTangents(const MeshData& in);

// The triangles the faces are drawn with, as positions in `in.indices`: a triangle as it is, a quad cut
// along its shorter uv diagonal as MikkTSpace cuts it (ties, and meshes without uvs: the shorter diagonal in
// space, then 0-2), a larger polygon as the fan (0, k, k+1). Throws std::invalid_argument as above.
std::vector<uint32_t> triangulateFaces(const MeshData& in, const std::vector<uint32_t>& faceSizes);

}  // namespace cglab
