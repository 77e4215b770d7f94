// Geometry builders: counts, only the attributes asked for, outward winding, the analytic shapes.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "common/scene/geometry.h"

using namespace cglab;

namespace {
// Every triangle's face normal points to the same side as the vertex normals.
void expectOutwardWinding(const MeshData& m) {
  for (size_t t = 0; t < m.triangleCount(); ++t) {
    const uint32_t* i = &m.indices[3 * t];
    const glm::vec3 a = m.positions[i[0]], b = m.positions[i[1]], c = m.positions[i[2]];
    const glm::vec3 face = glm::cross(b - a, c - a);
    if (glm::length(face) < 1e-9f) continue;  // the sphere's pole triangles have zero area
    const glm::vec3 n = m.normals[i[0]] + m.normals[i[1]] + m.normals[i[2]];
    ASSERT_GT(glm::dot(face, n), 0.0f) << "triangle " << t;
  }
}
}  // namespace

TEST(Geometry, SphereCountsAndAttributes) {
  const MeshData m = sphere(48, Position | Normal);
  EXPECT_EQ(m.vertexCount(), 49u * 49u);
  EXPECT_EQ(m.triangleCount(), 2u * 48u * 48u);
  EXPECT_EQ(m.normals.size(), m.positions.size());
  EXPECT_TRUE(m.uvs.empty());       // not asked for, not built
  EXPECT_TRUE(m.tangents.empty());
  EXPECT_EQ(m.vertexBytes(), m.positions.size() * 2 * sizeof(glm::vec3));
  const MeshData full = sphere(48, Position | Normal | UV | Tangent);
  EXPECT_EQ(full.vertexBytes(), full.positions.size() * (2 * sizeof(glm::vec3) + sizeof(glm::vec2) + sizeof(glm::vec4)));
}

TEST(Geometry, SphereIsTheUnitSphereWithTheLecturesTangents) {
  const int prec = 16;
  const MeshData m = sphere(prec, Position | Normal | UV | Tangent);
  for (size_t k = 0; k < m.vertexCount(); ++k) {
    // row i at θ = iπ/prec from the south pole, column j at φ = 2πj/prec: (−cos φ sin θ, −cos θ, sin φ sin θ)
    const double theta = glm::pi<double>() * double(k / (prec + 1)) / prec,
                 phi = glm::two_pi<double>() * double(k % (prec + 1)) / prec;
    const glm::dvec3 p(-std::cos(phi) * std::sin(theta), -std::cos(theta), std::sin(phi) * std::sin(theta));
    EXPECT_LT(glm::distance(glm::dvec3(m.positions[k]), p), 1e-6) << "vertex " << k;
    EXPECT_EQ(m.normals[k], m.positions[k]);
  }
  // row 0 is the south pole, row prec the north pole, with the lecture's pole tangent (0,0,-1)
  EXPECT_NEAR(m.positions[0].y, -1.0f, 1e-7f);
  EXPECT_NEAR(m.positions[size_t(prec) * (prec + 1)].y, 1.0f, 1e-7f);
  EXPECT_EQ(glm::vec3(m.tangents[0]), glm::vec3(0, 0, -1));
  // elsewhere T = cross(Y, P), and dP/du points along it (u grows with j)
  const size_t k = 5 * (prec + 1) + 3;
  EXPECT_EQ(glm::vec3(m.tangents[k]), glm::cross(glm::vec3(0, 1, 0), m.positions[k]));
  EXPECT_GT(glm::dot(glm::vec3(m.tangents[k]), m.positions[k + 1] - m.positions[k]), 0.0f);
  // the seam is duplicated: u = 0 and u = 1 at the same position
  EXPECT_NEAR(glm::distance(m.positions[k - 3], m.positions[k - 3 + prec]), 0.0f, 1e-6f);
  EXPECT_EQ(m.uvs[k - 3 + prec].x, 1.0f);
  expectOutwardWinding(m);
}

TEST(Geometry, TorusMatchesItsParametricForm) {
  const float inner = 0.5f, outer = 0.2f;
  const MeshData m = torus(inner, outer, 24, Position | Normal);
  EXPECT_EQ(m.vertexCount(), 25u * 25u);
  for (size_t k = 0; k < m.vertexCount(); ++k) {
    const glm::vec3 p = m.positions[k], n = m.normals[k];
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    // P - outer·n lies on the ring of radius `inner` in the xz plane
    const glm::vec3 centre = p - outer * n;
    EXPECT_NEAR(centre.y, 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(centre), inner, 1e-6f);
  }
  expectOutwardWinding(m);
}

TEST(Geometry, PlaneGridFacesUp) {
  const MeshData m = planeGrid(2.0f, 5, Position | Normal | UV);
  EXPECT_EQ(m.vertexCount(), 25u);
  EXPECT_EQ(m.triangleCount(), 32u);
  EXPECT_EQ(m.uvs.front(), glm::vec2(0, 1));  // first row is the far edge, v = 1
  expectOutwardWinding(m);
}

TEST(Geometry, RejectsDegenerateResolution) {
  EXPECT_THROW(sphere(2, Position), std::invalid_argument);
  EXPECT_THROW(torus(0.5f, 0.2f, 1, Position), std::invalid_argument);
  EXPECT_THROW(planeGrid(1, 1, Position), std::invalid_argument);
}
