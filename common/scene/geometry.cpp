#include "common/scene/geometry.h"

#include <cmath>
#include <stdexcept>

#include <glm/gtc/constants.hpp>

namespace cglab {

size_t MeshData::vertexBytes() const {
  return positions.size() * sizeof(glm::vec3) + normals.size() * sizeof(glm::vec3) +
         uvs.size() * sizeof(glm::vec2) + (tangents.size() + referenceTangents.size()) * sizeof(glm::vec4);
}

namespace {

// A (rows+1) x (cols+1) vertex lattice, two triangles per cell. Seen from the side the normals point to,
// the triangles are counter-clockwise when cross(dP/dcol, dP/drow) points along the normal (`rowsLeft`)
// and need the other order otherwise.
void latticeIndices(MeshData& m, int rows, int cols, bool rowsLeft) {
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const uint32_t a = i * (cols + 1) + j, b = a + 1, c = a + (cols + 1), d = c + 1;
      if (rowsLeft)
        m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
      else
        m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
}

void keep(MeshData& m, unsigned attrs) {
  m.attrs = attrs | Position;
  if (!(attrs & Normal)) m.normals.clear();
  if (!(attrs & UV)) m.uvs.clear();
  if (!(attrs & Tangent)) m.tangents.clear();
}

}  // namespace

MeshData sphere(int prec, unsigned attrs) {
  if (prec < 3) throw std::invalid_argument("sphere: prec must be at least 3");
  MeshData m;
  const double pi = glm::pi<double>();
  for (int i = 0; i <= prec; ++i)
    for (int j = 0; j <= prec; ++j) {
      // the lecture's loop, in double: latitude from the south pole (y = -1) up, longitude j
      const double y = std::cos(pi - i * pi / prec);
      const double r = std::abs(std::cos(std::asin(y)));
      const double x = -std::cos(j * 2 * pi / prec) * r;
      const double z = std::sin(j * 2 * pi / prec) * r;
      const glm::vec3 p(x, y, z);
      m.positions.push_back(p);
      m.normals.push_back(p);
      m.uvs.emplace_back(float(j) / prec, float(i) / prec);
      const bool pole = i == 0 || i == prec;  // the lecture tests x==0 && y==±1 && z==0
      m.tangents.emplace_back(pole ? glm::vec3(0, 0, -1) : glm::cross(glm::vec3(0, 1, 0), p), 1.0f);
    }
  latticeIndices(m, prec, prec, true);
  keep(m, attrs);
  m.closed = true;
  return m;
}

MeshData torus(float inner, float outer, int prec, unsigned attrs) {
  if (prec < 3) throw std::invalid_argument("torus: prec must be at least 3");
  MeshData m;
  const float tau = glm::two_pi<float>();
  for (int i = 0; i <= prec; ++i) {      // around the ring (about y)
    const float ring = tau * i / prec;
    for (int j = 0; j <= prec; ++j) {    // around the tube
      const float tube = tau * j / prec;
      const glm::vec3 radial(std::cos(ring), 0, -std::sin(ring));  // from the y axis to the tube centre
      const glm::vec3 n = std::cos(tube) * radial + std::sin(tube) * glm::vec3(0, 1, 0);
      m.positions.push_back(inner * radial + outer * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(float(i) / prec, float(j) / prec);
      m.tangents.emplace_back(glm::vec3(-std::sin(ring), 0, -std::cos(ring)), 1.0f);  // T = dP/du
    }
  }
  latticeIndices(m, prec, prec, false);
  keep(m, attrs);
  m.closed = true;
  return m;
}

MeshData planeGrid(float size, int n, unsigned attrs) { return planeGrid(size, n, n, attrs); }

MeshData planeGrid(float size, int nu, int nv, unsigned attrs) {
  if (nu < 2 || nv < 2) throw std::invalid_argument("plane grid: at least 2 vertices per side");
  MeshData m;
  for (int i = 0; i < nv; ++i)      // rows from v = 1 (far, -z) to v = 0 (near, +z)
    for (int j = 0; j < nu; ++j) {
      const float u = float(j) / (nu - 1), v = 1.0f - float(i) / (nv - 1);
      m.positions.emplace_back((u - 0.5f) * size, 0.0f, (0.5f - v) * size);
      m.normals.emplace_back(0, 1, 0);
      m.uvs.emplace_back(u, v);
      m.tangents.emplace_back(1, 0, 0, 1);
    }
  latticeIndices(m, nv - 1, nu - 1, false);
  keep(m, attrs);
  return m;
}

}  // namespace cglab
