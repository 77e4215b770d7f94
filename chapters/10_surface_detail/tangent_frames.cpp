#include "tangent_frames.h"

#include "common/scene/mesh_file.h"
#include "common/scene/tangents.h"

namespace cglab {

std::vector<ParamDecl> tangentFrameParams() {
  return {
      ParamDecl::choice("tangents", "linear",
                        {"lecture", "linear", "vertex_normalized", "generated", "derivative", "stored"},
                        "sphere tangents: lecture (pole = (0,0,-1)), linear (cross(Y,P), exact), per-vertex "
                        "normalized, generated (MikkTSpace), derivative (no attribute), stored (a glTF file's own)"),
      ParamDecl::choice("handedness", "w", {"w", "lecture"},
                        "w: B = w·cross(N,T) (glTF, MikkTSpace), green = +V; lecture: B = cross(T,N), relief lit upside down"),
  };
}

MeshData withTangents(MeshData m, const std::string& mode) {
  if (mode == "generated" || (m.tangents.empty() && mode != "derivative")) return generateTangents(m);
  if (mode == "derivative") m.tangents.clear(), m.attrs &= ~unsigned(Tangent);  // built per fragment instead
  return m;
}

MeshData meshFileWithTangents(const std::string& path, const std::string& mode) {
  const unsigned all = Position | Normal | UV | Tangent;
  if (mode == "derivative") return loadMeshFile(path, Position | Normal | UV).mesh;
  if (mode != "stored") return loadMeshFile(path, all).mesh;
  // the file's tangents, each corner with the generated one beside it for view=tangent_error
  FileMesh stored = loadMeshFile(path, all, TangentSource::Stored);
  const FileMesh generated = loadMeshFile(path, all);
  stored.mesh.referenceTangents.resize(stored.mesh.vertexCount());
  for (size_t c = 0; c < stored.cornerVertex.size(); ++c)
    stored.mesh.referenceTangents[stored.cornerVertex[c]] = generated.mesh.tangents[generated.cornerVertex[c]];
  return std::move(stored.mesh);
}

MeshData sphereWithTangents(int prec, const std::string& mode) {
  MeshData m = withTangents(sphere(prec, Position | Normal | UV | Tangent), mode);
  for (size_t k = 0; k < m.positions.size() && (mode == "linear" || mode == "vertex_normalized"); ++k) {
    const glm::vec3 exact = glm::cross(glm::vec3(0, 1, 0), m.positions[k]);  // zero at the poles
    const bool pole = glm::length(exact) < 1e-6f;
    // the naive fix normalizes per vertex: NaN at the poles, guarded there with the lecture's (0,0,-1)
    m.tangents[k] = glm::vec4(mode == "linear" ? exact : pole ? glm::vec3(0, 0, -1) : glm::normalize(exact), 1);
  }
  return m;
}

}  // namespace cglab
