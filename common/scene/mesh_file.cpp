#include "common/scene/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/i18n/text.h"
#include "common/params/params.h"
#include "common/scene/gltf.h"
#include "common/scene/obj.h"
#include "common/measure/statistics.h"

namespace cglab {

namespace {

// The triangles whose uvs span no area: |cross(uv1 - uv0, uv2 - uv0)| below 1e-12 (a millionth of a texel's
// area for a 1000-texel map, where float uvs themselves hold 1e-7 steps)
size_t uvDegenerate(const MeshData& m) {
  if (m.uvs.empty()) return 0;
  size_t n = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::dvec2 a = m.uvs[m.indices[t]], b = m.uvs[m.indices[t + 1]], c = m.uvs[m.indices[t + 2]];
    const glm::dvec2 e = b - a, f = c - a;
    n += !(std::abs(e.x * f.y - e.y * f.x) >= 1e-12);
  }
  return n;
}

FileMesh loadMeshFileOfFormat(const std::string& path, unsigned attrs, TangentSource tangents) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".gltf" || ext == ".glb") return loadGltfMesh(path, attrs, tangents);
  if (ext != ".obj")
    throw InputError(trf("mesh '%s': unknown mesh format '%s'; give a Wavefront .obj or a glTF 2.0 .gltf or .glb file",
                         path.c_str(), ext.c_str()));
  if (tangents == TangentSource::Stored && (attrs & Tangent))
    throw InputError(trf("mesh '%s': an OBJ stores no tangents; use tangents=generated, or a glTF file with a TANGENT "
                         "attribute",
                         path.c_str()));
  return loadObjMesh(path, attrs);
}

}  // namespace

FileMesh loadMeshFile(const std::string& path, unsigned attrs, TangentSource tangents) {
  FileMesh m = loadMeshFileOfFormat(path, attrs, tangents);
  m.mesh.uvDegenerateTriangles = uvDegenerate(m.mesh);
  return m;
}

StoredTangentError storedTangentError(const FileMesh& generated) {
  StoredTangentError e;
  for (size_t c = 0; c < generated.storedTangents.size(); ++c) {
    const glm::dvec4 s = generated.storedTangents[c], g = generated.mesh.tangents[generated.cornerVertex[c]];
    const glm::dvec3 a(s), b(g);
    const double deg = glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
    e.maxDeg = nanMax(e.maxDeg, deg);
    e.wMismatches += (s.w < 0) != (g.w < 0);
  }
  return e;
}

}  // namespace cglab
