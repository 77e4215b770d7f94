// Tangent generation for any mesh with normals and uvs: MikkTSpace's method (Mikkelsen 2008), our own code.
#pragma once

#include "common/scene/geometry.h"

namespace cglab {

// Returns the mesh with Position|Normal|UV|Tangent, tangents in geometry.h's convention (B = w·cross(T, N),
// so an unmirrored uv layout has w = -1). Face corners are regrouped by (position, normal, uv, sign): a
// vertex shared across a uv mirror is split, equal corners are welded; vertices are numbered in order of
// first appearance and the triangles keep their order, so out.indices[c] is the vertex of input corner c.
// Ignores `in.tangents`. Throws std::invalid_argument when `in` lacks normals or uvs.
MeshData generateTangents(const MeshData& in);

}  // namespace cglab
