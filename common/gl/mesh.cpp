#include "common/gl/mesh.h"

namespace cglab::gl {

namespace {
template <class T>
void attribute(GLuint vao, GLuint buffer, GLuint location, const std::vector<T>& data) {
  glNamedBufferStorage(buffer, GLsizeiptr(data.size() * sizeof(T)), data.data(), 0);
  glVertexArrayVertexBuffer(vao, location, buffer, 0, sizeof(T));
  glVertexArrayAttribFormat(vao, location, sizeof(T) / sizeof(float), GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, location, location);
  glEnableVertexArrayAttrib(vao, location);
}
}  // namespace

Mesh::Mesh(const MeshData& d) : closed(d.closed) {
  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(6, buffers_);
  // locations as the lecture's shaders declare them
  attribute(vao_, buffers_[0], 0, d.positions);
  if (!d.normals.empty()) attribute(vao_, buffers_[1], 1, d.normals);
  if (!d.uvs.empty()) attribute(vao_, buffers_[2], 2, d.uvs);
  if (!d.tangents.empty()) attribute(vao_, buffers_[3], 3, d.tangents);
  if (!d.referenceTangents.empty()) attribute(vao_, buffers_[5], 4, d.referenceTangents);
  glNamedBufferStorage(buffers_[4], GLsizeiptr(d.indexBytes()), d.indices.data(), 0);
  glVertexArrayElementBuffer(vao_, buffers_[4]);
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
