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
  // preamble: lines inserted after the tier's #version line (e.g. #defines)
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
  // Uniforms are set on the program in use (OpenGL ES 3.0 has no glProgramUniform): set() makes this one
  // current, as drawing with it needs anyway.
  void set(std::string_view name, float v) { use(), glUniform1f(location(name), v); }
  void set(std::string_view name, int v) { use(), glUniform1i(location(name), v); }
  void set(std::string_view name, const glm::vec2& v) { use(), glUniform2fv(location(name), 1, &v[0]); }
  void set(std::string_view name, const glm::vec3& v) { use(), glUniform3fv(location(name), 1, &v[0]); }
  void set(std::string_view name, const glm::vec4& v) { use(), glUniform4fv(location(name), 1, &v[0]); }
  void set(std::string_view name, const glm::mat4& m) { use(), glUniformMatrix4fv(location(name), 1, GL_FALSE, &m[0][0]); }
  // A float array from its first element on: `name` is the array's name, without [0]
  void set(std::string_view name, std::span<const float> v) { use(), glUniform1fv(location(name), GLsizei(v.size()), v.data()); }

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
// A sampler's texture unit, from a `layout (binding=N)` the tier cannot compile: set as a uniform instead.
struct SamplerBinding {
  std::string name;
  int unit = 0;
};
// Expands #include lines (paths relative to shaderRoot()) and puts the tier's header (shaderHeader(),
// common/gl/tier.h) and `preamble` in place of the #version line; `files` receives every file read (the top
// one first), `lines` the origin of each line of the result, so that a compiler's line names the right file
// and line, `samplers` the bindings rewritten. Throws on a missing include.
std::string preprocess(const std::filesystem::path& file, const std::string& preamble,
                       std::vector<std::filesystem::path>& files, std::vector<SourceLine>* lines = nullptr,
                       std::vector<SamplerBinding>* samplers = nullptr);

}  // namespace cglab::gl
