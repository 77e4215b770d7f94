// A MeshData on the GPU: one VAO, one buffer per attribute that was built, an index buffer.
#pragma once

#include "common/gl/gl.h"
#include "common/scene/geometry.h"

namespace cglab::gl {

class Mesh {
 public:
  explicit Mesh(const MeshData& data);
  ~Mesh();
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;
  void draw() const;  // back faces culled where the mesh is closed
  void drawPatches() const;  // the same triangles as 3-vertex patches, for tessellation shaders
  // Each vertex once, as an instance of `count` vertices of `mode`: the vertex's attributes hold over the
  // instance and gl_VertexID numbers its vertices. A glyph per vertex (10.2's tangent frames) on every tier,
  // where a geometry shader would be GL only.
  void drawPerVertex(GLenum mode, GLsizei count) const;
  size_t vertices = 0, triangles = 0, bytes = 0;  // bytes: vertex + index buffers
  size_t uvDegenerateTriangles = 0;                // MeshData's
  bool closed = false;

 private:
  GLuint vao_ = 0, buffers_[6] = {};
  mutable GLuint perVertexVao_ = 0;  // the same buffers, one step per instance; made on first use
  GLint components_[5] = {};         // per location 0..4: floats per vertex, 0 where the mesh has none
  GLsizei indexCount_ = 0;
};

}  // namespace cglab::gl
