// glTF 2.0 meshes (.gltf, .glb) through Debian's libtinygltf-dev.
#pragma once

#include <string>

#include "common/scene/mesh_file.h"

namespace cglab {

// Reads every triangle primitive of the default scene (else every mesh), node transforms applied: POSITION,
// NORMAL (flat normals where absent, as the glTF spec asks), TEXCOORD_0 with v turned to our origin
// (v' = 1 − v: glTF's v runs down the image, ours up), indices, TANGENT (kept in storedTangents, a file
// corner each, and drawn with TangentSource::Stored) and the first material's normal texture when it is a
// file. Tangent with TangentSource::Generated builds them with generateTangents. Each face is a triangle.
// Throws InputError naming the file, the element and the fix for schema errors, missing buffers, accessors
// outside their buffers, wrong accessor types, indices out of range, values that are not finite, zero
// normals, point and line primitives, and missing texture coordinates or tangents when asked for.
FileMesh loadGltfMesh(const std::string& path, unsigned attrs, TangentSource tangents);

}  // namespace cglab
