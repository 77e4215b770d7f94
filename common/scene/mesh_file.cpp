#include "common/scene/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/params/params.h"
#include "common/scene/gltf.h"
#include "common/scene/obj.h"

namespace cglab {

FileMesh loadMeshFile(const std::string& path, unsigned attrs, TangentSource tangents) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".gltf" || ext == ".glb") return loadGltfMesh(path, attrs, tangents);
  if (ext != ".obj")
    throw InputError("mesh '" + path + "': unknown mesh format '" + ext +
                     "'; give a Wavefront .obj or a glTF 2.0 .gltf or .glb file");
  if (tangents == TangentSource::Stored && (attrs & Tangent))
    throw InputError("mesh '" + path + "': an OBJ stores no tangents; use tangents=generated, or a glTF file with "
                     "a TANGENT attribute");
  return loadObjMesh(path, attrs);
}

StoredTangentError storedTangentError(const FileMesh& generated) {
  StoredTangentError e;
  for (size_t c = 0; c < generated.storedTangents.size(); ++c) {
    const glm::dvec4 s = generated.storedTangents[c], g = generated.mesh.tangents[generated.cornerVertex[c]];
    const glm::dvec3 a(s), b(g);
    const double deg = glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
    e.maxDeg = std::isnan(deg) || std::isnan(e.maxDeg) ? NAN : std::max(e.maxDeg, deg);
    e.wMismatches += (s.w < 0) != (g.w < 0);
  }
  return e;
}

}  // namespace cglab
