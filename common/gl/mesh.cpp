#include "common/gl/mesh.h"

#include <type_traits>

namespace cglab::gl {

namespace {
// Into the bound vertex array: `data` as the attribute at `location`, tightly packed floats.
template <class T>
void attribute(GLuint buffer, GLuint location, const std::vector<T>& data) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(location, sizeof(T) / sizeof(float), GL_FLOAT, GL_FALSE, sizeof(T), nullptr);
  glEnableVertexAttribArray(location);
}
}  // namespace

// The buffer of each attribute location (buffers_[4] holds the indices).
constexpr int kBufferOf[5] = {0, 1, 2, 3, 5};

Mesh::Mesh(const MeshData& d) : uvDegenerateTriangles(d.uvDegenerateTriangles), closed(d.closed) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(6, buffers_);
  glBindVertexArray(vao_);
  // locations as the lecture's shaders declare them
  auto add = [&](GLuint location, const auto& data) {
    using T = typename std::decay_t<decltype(data)>::value_type;
    if (data.empty()) return;
    attribute(buffers_[kBufferOf[location]], location, data);
    components_[location] = GLint(sizeof(T) / sizeof(float));
  };
  add(0, d.positions), add(1, d.normals), add(2, d.uvs), add(3, d.tangents), add(4, d.referenceTangents);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[4]);  // kept by the vertex array
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(d.indexBytes()), d.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  indexCount_ = GLsizei(d.indices.size());
  vertices = d.vertexCount(), triangles = d.triangleCount(), bytes = d.vertexBytes() + d.indexBytes();
}

Mesh::~Mesh() {
  glDeleteBuffers(6, buffers_);
  glDeleteVertexArrays(1, &vao_);
  if (perVertexVao_) glDeleteVertexArrays(1, &perVertexVao_);
}

void Mesh::draw() const {
  if (closed) glEnable(GL_CULL_FACE);
  else glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
}

void Mesh::drawPerVertex(GLenum mode, GLsizei count) const {
  if (!perVertexVao_) {
    glGenVertexArrays(1, &perVertexVao_);
    glBindVertexArray(perVertexVao_);
    for (GLuint location = 0; location < 5; ++location) {
      if (!components_[location]) continue;
      glBindBuffer(GL_ARRAY_BUFFER, buffers_[kBufferOf[location]]);
      glVertexAttribPointer(location, components_[location], GL_FLOAT, GL_FALSE, 0, nullptr);
      glVertexAttribDivisor(location, 1);
      glEnableVertexAttribArray(location);
    }
  }
  glDisable(GL_CULL_FACE);
  glBindVertexArray(perVertexVao_);
  glDrawArraysInstanced(mode, 0, count, GLsizei(vertices));
}

void Mesh::drawPatches() const {
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_);
  glPatchParameteri(GL_PATCH_VERTICES, 3);
  glDrawElements(GL_PATCHES, indexCount_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace cglab::gl
