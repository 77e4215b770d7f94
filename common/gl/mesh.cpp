#include "common/gl/mesh.h"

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

Mesh::Mesh(const MeshData& d) : closed(d.closed) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(6, buffers_);
  glBindVertexArray(vao_);
  // locations as the lecture's shaders declare them
  attribute(buffers_[0], 0, d.positions);
  if (!d.normals.empty()) attribute(buffers_[1], 1, d.normals);
  if (!d.uvs.empty()) attribute(buffers_[2], 2, d.uvs);
  if (!d.tangents.empty()) attribute(buffers_[3], 3, d.tangents);
  if (!d.referenceTangents.empty()) attribute(buffers_[5], 4, d.referenceTangents);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[4]);  // kept by the vertex array
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(d.indexBytes()), d.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  indexCount_ = GLsizei(d.indices.size());
  vertices = d.vertexCount(), triangles = d.triangleCount(), bytes = d.vertexBytes() + d.indexBytes();
}

Mesh::~Mesh() {
  glDeleteBuffers(6, buffers_);
  glDeleteVertexArrays(1, &vao_);
}

void Mesh::draw() const {
  if (closed) glEnable(GL_CULL_FACE);
  else glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
}

void Mesh::drawPatches() const {
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_);
  glPatchParameteri(GL_PATCH_VERTICES, 3);
  glDrawElements(GL_PATCHES, indexCount_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace cglab::gl
