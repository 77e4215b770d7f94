// Geometry builders. Each makes only the attributes asked for, so a step that needs no tangents pays
// for none. Attribute locations are the lecture's: vertPos 0, vertNormal 1, texCoord 2, vertTangent 3.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace cglab {

enum Attr : unsigned { Position = 1, Normal = 2, UV = 4, Tangent = 8 };

struct MeshData {
  unsigned attrs = 0;
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  // xyz = T = dP/du; w = sign such that B = dP/dv = w * cross(N, T), as MikkTSpace and glTF store it: an
  // unmirrored uv layout has w = +1. The lecture's shader builds B = cross(T, N), which there is -dP/dv.
  std::vector<glm::vec4> tangents;
  // Optional, location 4 (vertReferenceTangent): other tangents to measure `tangents` against, e.g. the
  // generated ones for a file's stored tangents. Not part of `attrs`.
  std::vector<glm::vec4> referenceTangents;
  std::vector<uint32_t> indices;    // triangles
  // A closed surface wound counter-clockwise seen from outside: its back faces are never visible, so they
  // are culled (measured, 10.2's default sphere at 1280x720 on llvmpipe: 155 ms a frame drawn, 44 ms culled).
  bool closed = false;
  // Of a mesh file: its triangles whose uvs span no area, where dP/du and dP/dv, and so the tangent, are not
  // defined (the tangent generator guesses one); shown as a note (Resources::inputNotes)
  size_t uvDegenerateTriangles = 0;
  size_t vertexCount() const { return positions.size(); }
  size_t triangleCount() const { return indices.size() / 3; }
  size_t vertexBytes() const;  // bytes of the attribute arrays actually built
  size_t indexBytes() const { return indices.size() * sizeof(uint32_t); }
};

// The lecture's sphere: unit radius, (prec+1)^2 vertices, seam vertices duplicated, uv = (j/prec, i/prec);
// its tangents are cross((0,1,0), P) with the lecture's pole value (0,0,-1).
MeshData sphere(int prec, unsigned attrs);
// The textbook's torus: ring radius `inner` in the xz plane, tube radius `outer`, (prec+1)^2 vertices.
MeshData torus(float inner, float outer, int prec, unsigned attrs);
// A square grid in the xz plane (y = 0, normal +y), side `size`, n vertices per side, uv in [0,1]^2.
MeshData planeGrid(float size, int n, unsigned attrs);
// The same square with nu vertices along u (x) and nv along v (z), so that the cells can match the texels of
// a map that is not square; planeGrid(size, n, attrs) is planeGrid(size, n, n, attrs).
MeshData planeGrid(float size, int nu, int nv, unsigned attrs);

}  // namespace cglab
