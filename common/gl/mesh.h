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
  size_t vertices = 0, triangles = 0, bytes = 0;  // bytes: vertex + index buffers
  bool closed = false;

 private:
  GLuint vao_ = 0, buffers_[6] = {};
  GLsizei indexCount_ = 0;
};

}  // namespace cglab::gl
