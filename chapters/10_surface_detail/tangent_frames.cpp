#include "tangent_frames.h"

#include "common/scene/tangents.h"

namespace cglab {

std::vector<ParamDecl> tangentFrameParams() {
  return {
      ParamDecl::choice("tangents", "linear", {"lecture", "linear", "vertex_normalized", "generated", "derivative"},
                        "sphere tangents: lecture (pole = (0,0,-1)), linear (cross(Y,P), exact), per-vertex "
                        "normalized, generated (MikkTSpace), derivative (no attribute)"),
      ParamDecl::choice("handedness", "w", {"w", "lecture"},
                        "w: B = w·cross(T,N), green = +V; lecture: B = cross(T,N), the relief lit upside down"),
  };
}

MeshData withTangents(MeshData m, const std::string& mode) {
  if (mode == "generated" || (m.tangents.empty() && mode != "derivative")) return generateTangents(m);
  if (mode == "derivative") m.tangents.clear(), m.attrs &= ~unsigned(Tangent);  // built per fragment instead
  return m;
}

MeshData sphereWithTangents(int prec, const std::string& mode) {
  MeshData m = withTangents(sphere(prec, Position | Normal | UV | Tangent), mode);
  for (size_t k = 0; k < m.positions.size() && (mode == "linear" || mode == "vertex_normalized"); ++k) {
    const glm::vec3 exact = glm::cross(glm::vec3(0, 1, 0), m.positions[k]);  // zero at the poles
    const bool pole = glm::length(exact) < 1e-6f;
    // the naive fix normalizes per vertex: NaN at the poles, guarded there with the lecture's (0,0,-1)
    m.tangents[k] = glm::vec4(mode == "linear" ? exact : pole ? glm::vec3(0, 0, -1) : glm::normalize(exact), -1);
  }
  return m;
}

}  // namespace cglab
