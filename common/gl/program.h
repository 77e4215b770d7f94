// Shader programs from files under shaders/, with `#include "common/x.glsl"`, generated #defines for
// enum parameters, compile errors reported as file:line, and hot reload that keeps the last good program.
#pragma once

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "common/gl/gl.h"

namespace cglab::gl {

std::filesystem::path shaderRoot();  // $CGLAB_SHADER_DIR, else the source tree's shaders/

class Program {
 public:
  // stages: paths relative to shaderRoot(), stage taken from the extension (.vert .frag .tesc .tese .geom)
  // preamble: lines inserted after the file's #version line (e.g. #defines)
  Program(std::vector<std::string> stages, std::string preamble = "");
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  bool ok() const { return id_ != 0; }
  const std::string& error() const { return error_; }  // "file:line: message" of the last failed build
  GLuint id() const { return id_; }
  // Recompiles when a source or included file changed on disk; returns true when a new program took over.
  bool reloadIfChanged();

  // The uniform's location, asked of GL once per name (a name is looked up without copying it)
  GLint location(std::string_view name);
  void use() const { glUseProgram(id_); }
  void set(std::string_view name, float v) { glProgramUniform1f(id_, location(name), v); }
  void set(std::string_view name, int v) { glProgramUniform1i(id_, location(name), v); }
  void set(std::string_view name, const glm::vec2& v) { glProgramUniform2fv(id_, location(name), 1, &v[0]); }
  void set(std::string_view name, const glm::vec3& v) { glProgramUniform3fv(id_, location(name), 1, &v[0]); }
  void set(std::string_view name, const glm::vec4& v) { glProgramUniform4fv(id_, location(name), 1, &v[0]); }
  void set(std::string_view name, const glm::mat4& m) {
    glProgramUniformMatrix4fv(id_, location(name), 1, GL_FALSE, &m[0][0]);
  }
  // A float array from its first element on: `name` is the array's name, without [0]
  void set(std::string_view name, std::span<const float> v) {
    glProgramUniform1fv(id_, location(name), GLsizei(v.size()), v.data());
  }

 private:
  bool build();  // false keeps the previous program
  std::vector<std::string> stages_;
  std::string preamble_;
  GLuint id_ = 0;
  std::string error_;
  std::map<std::string, GLint, std::less<>> locations_;
  std::map<std::filesystem::path, std::filesystem::file_time_type> watched_;
};

// Where a line of a preprocessed shader came from: files[file], line `line`; file -1: the preamble.
struct SourceLine {
  int file = 0, line = 0;
};
// Expands #include lines (paths relative to shaderRoot()); `files` receives every file read (the top one
// first), `lines` the origin of each line of the result, so that a compiler's line names the right file
// and line. Throws on a missing include.
std::string preprocess(const std::filesystem::path& file, const std::string& preamble,
                       std::vector<std::filesystem::path>& files, std::vector<SourceLine>* lines = nullptr);

}  // namespace cglab::gl
