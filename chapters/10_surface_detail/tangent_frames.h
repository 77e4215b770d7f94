// What steps 10.2-10.4 share about tangent frames: the parameters of calc_new_normal.glsl and the meshes
// carrying the tangents each `tangents` mode stores.
#pragma once

#include <vector>

#include "common/lesson/step.h"
#include "common/params/params.h"
#include "common/scene/geometry.h"

namespace cglab {

// tangents, handedness: the uniforms of shaders/10_surface_detail/calc_new_normal.glsl.
std::vector<ParamDecl> tangentFrameParams();
// The counter calc_new_normal.glsl writes.
inline CounterDecl tangentFallbackCounter() {
  return {"fallback", CounterDecl::Events, "fragments whose tangent was too short to normalize"};
}

// The lecture's sphere with the tangents `mode` stores: lecture (pole (0,0,-1)), linear (cross(Y,P), zero at
// the poles), vertex_normalized (normalized per vertex, the poles guarded), generated (MikkTSpace-style),
// derivative (no tangent attribute: the shader builds T from screen derivatives).
MeshData sphereWithTangents(int prec, const std::string& mode);
// Any mesh with positions, normals and uvs: its own analytic tangents unless generated is asked for (or it
// has none); derivative drops them; stored keeps the builder's own (the sphere's are the lecture's).
MeshData withTangents(MeshData m, const std::string& mode);
// A mesh file (.obj, .gltf, .glb): stored takes the file's tangents (glTF TANGENT) with the generated ones
// as referenceTangents, derivative none, every other mode generates them (MikkTSpace's rules, quads and
// polygons as the file's faces).
MeshData meshFileWithTangents(const std::string& path, const std::string& mode);

}  // namespace cglab
