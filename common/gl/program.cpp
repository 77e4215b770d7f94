#include "common/gl/program.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "common/gl/tier.h"
#include "common/i18n/text.h"

namespace cglab::gl {

namespace fs = std::filesystem;

fs::path shaderRoot() {
  const char* env = std::getenv("CGLAB_SHADER_DIR");
  return env && *env ? fs::path(env) : fs::path(CGLAB_SOURCE_DIR) / "shaders";
}

namespace {

// The info log of a shader (glGetShaderiv, glGetShaderInfoLog) or a program (glGetProgramiv, ...InfoLog).
template <class GetIv, class GetLog>
std::string infoLog(GLuint object, GetIv getiv, GetLog getLog) {
  GLint len = 0;
  getiv(object, GL_INFO_LOG_LENGTH, &len);
  std::string log(size_t(std::max(len, 1)), '\0');
  getLog(object, len, nullptr, log.data());
  return log;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(trf("%s: cannot read shader file", p.string().c_str()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

GLenum stageOf(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  const Capabilities& c = capabilities();
  auto lacks = [&](const char* format) {  // "%s: %s has no ... shaders (...)": the file, the tier
    return std::runtime_error(trf(format, path.c_str(), tierName(c.tier)));
  };
  if (ext == ".vert") return GL_VERTEX_SHADER;
  if (ext == ".frag") return GL_FRAGMENT_SHADER;
  if (ext == ".geom" && !c.geometryShaders)
    throw lacks("%s: %s has no geometry shaders (docs/architecture.md, \"GL tiers\")");
  if (ext == ".geom") return GL_GEOMETRY_SHADER;
  if ((ext == ".tesc" || ext == ".tese") && !c.tessellation)
    throw lacks("%s: %s has no tessellation shaders (docs/architecture.md, \"GL tiers\")");
  if (ext == ".tesc") return GL_TESS_CONTROL_SHADER;
  if (ext == ".tese") return GL_TESS_EVALUATION_SHADER;
  throw std::runtime_error(trf("%s: unknown shader stage (use .vert .frag .geom .tesc .tese)", path.c_str()));
}

// Appends `file`, its includes expanded in place, to `out`, and for every line written where it came from.
// No #line directives: Mesa keeps a #line's source-string number for syntax errors but reports semantic
// ones (an undeclared name) against string 0, so an error in an include named the top file. The table of
// lines names the right file and line for both.
void expand(const fs::path& file, std::vector<fs::path>& files, std::vector<SourceLine>& lines, std::ostringstream& out,
            const std::string& preamble, std::vector<SamplerBinding>& samplers, int depth) {
  if (depth > 16) throw std::runtime_error(trf("%s: #include nested too deep (a cycle?)", file.string().c_str()));
  const int id = int(files.size());
  files.push_back(file);
  std::istringstream in(readFile(file));
  static const std::regex inc(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  // the lecture's `layout (binding=0) uniform sampler2D name;`, on a tier without binding qualifiers
  static const std::regex binding(R"(^(\s*)layout\s*\(\s*binding\s*=\s*(\d+)\s*\)\s*uniform\s+(sampler\w+)\s+(\w+)\s*;(.*)$)");
  const bool rewriteBindings = !capabilities().bindingQualifiers;
  // the lecture's `out vec4 fragColor;` beside the frame's outputs at location 1 (shaders/common/aov.glsl,
  // counters.glsl): GLSL ES 3.00 (4.3.8.2) wants a location on every output where there are several, and
  // WebGL2's compiler (ANGLE) holds to it where Mesa's does not; 0 is where an output without one goes anyway
  static const std::regex unlocatedOutput(R"(^(\s*)out\s+vec4\s+fragColor\s*;(.*)$)");
  const bool locateOutputs = capabilities().es;
  std::string line;
  int n = 0;
  auto include = [&](const std::string& name) {
    const fs::path target = shaderRoot() / name;
    if (!fs::exists(target))
      throw std::runtime_error(trf("%s:%d: #include \"%s\" not found under %s", file.string().c_str(), n, name.c_str(),
                                   shaderRoot().string().c_str()));
    expand(target, files, lines, out, "", samplers, depth + 1);
  };
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (std::regex_match(line, m, inc)) {
      include(m[1].str());
      continue;
    }
    if (line.rfind("#version", 0) == 0) {  // the tier's #version and defines, then the generated #defines
      // An #include among them is a framework file the pass puts in every stage (the per-pixel counting of
      // shaders/common/counters.glsl); the header's first line stands for the file's #version line.
      std::istringstream generated(shaderHeader() + preamble);
      bool first = true;
      for (std::string g; std::getline(generated, g); first = false) {
        std::smatch gm;
        if (std::regex_match(g, gm, inc)) {
          include(gm[1].str());
          continue;
        }
        out << g << "\n";
        lines.push_back(first ? SourceLine{id, n} : SourceLine{-1, 0});
      }
      continue;
    }
    if (rewriteBindings && std::regex_match(line, m, binding)) {  // the unit set after linking instead
      samplers.push_back({m[4].str(), std::stoi(m[2].str())});
      line = m[1].str() + "uniform " + m[3].str() + " " + m[4].str() + ";" + m[5].str();
    }
    if (locateOutputs && std::regex_match(line, m, unlocatedOutput))
      line = m[1].str() + "layout(location = 0) out vec4 fragColor;" + m[2].str();
    out << line << "\n";
    lines.push_back({id, n});
  }
}

// Mesa reports "ID:LINE(COL): error: ..." and ANGLE (WebGL2's compiler) "ERROR: ID:LINE: ...", with LINE
// counted in the expanded source: the file and line it came from replace ID:LINE.
std::string mapLog(const std::string& log, const std::vector<fs::path>& files, const std::vector<SourceLine>& lines) {
  static const std::regex loc(R"((\d+):(\d+)(?:\(\d+\))?(?=:))");
  std::string out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, loc)) {
      const size_t at = std::stoul(m[2]) - 1;
      if (at < lines.size() && lines[at].file >= 0)
        line = m.prefix().str() + files[size_t(lines[at].file)].string() + ":" + std::to_string(lines[at].line) +
               m.suffix().str();
      else if (at < lines.size())
        line = m.prefix().str() + tr("(the generated #defines)") + m.suffix().str();
    }
    out += line + "\n";
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace

std::string preprocess(const fs::path& file, const std::string& preamble, std::vector<fs::path>& files,
                       std::vector<SourceLine>* lines, std::vector<SamplerBinding>* samplers) {
  std::ostringstream out;
  std::vector<SourceLine> table;
  std::vector<SamplerBinding> bound;
  expand(file, files, table, out, preamble, bound, 0);
  if (lines) *lines = std::move(table);
  if (samplers) *samplers = std::move(bound);
  return out.str();
}

Program::Program(std::vector<std::string> stages, std::string preamble)
    : stages_(std::move(stages)), preamble_(std::move(preamble)) {
  build();
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

bool Program::build() {
  std::vector<GLuint> shaders;
  std::vector<SamplerBinding> samplers;
  std::map<fs::path, fs::file_time_type> watched;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  try {
    for (const auto& rel : stages_) {
      std::vector<fs::path> files;
      std::vector<SourceLine> lines;
      std::vector<SamplerBinding> stageSamplers;
      // CGLAB_FRAGMENT: the stage, for what only a fragment shader can do (shaders/common/counters.glsl)
      const std::string stageDefine = std::string("#define CGLAB_FRAGMENT ") + (stageOf(rel) == GL_FRAGMENT_SHADER ? "1\n" : "0\n");
      const std::string src = preprocess(shaderRoot() / rel, stageDefine + preamble_, files, &lines, &stageSamplers);
      samplers.insert(samplers.end(), stageSamplers.begin(), stageSamplers.end());
      for (const auto& f : files) watched[f] = fs::last_write_time(f);
      GLuint s = glCreateShader(stageOf(rel));
      shaders.push_back(s);
      const char* p = src.c_str();
      glShaderSource(s, 1, &p, nullptr);
      glCompileShader(s);
      GLint ok = 0;
      glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
      if (!ok) throw std::runtime_error(mapLog(infoLog(s, glGetShaderiv, glGetShaderInfoLog).c_str(), files, lines));
    }
    GLuint prog = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(prog, s);
    glLinkProgram(prog);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
      const std::string log = infoLog(prog, glGetProgramiv, glGetProgramInfoLog);
      glDeleteProgram(prog);
      std::string names;
      for (const auto& s : stages_) names += (names.empty() ? "" : " + ") + s;
      throw std::runtime_error(trf("%s: link error: %s", names.c_str(), log.c_str()));
    }
    cleanup();
    glUseProgram(prog);
    for (const auto& [name, unit] : samplers) glUniform1i(glGetUniformLocation(prog, name.c_str()), unit);
    if (id_) glDeleteProgram(id_);
    id_ = prog;
    locations_.clear();
    error_.clear();
    watched_ = std::move(watched);
    return true;
  } catch (const std::exception& e) {
    cleanup();
    error_ = e.what();
    // A file that failed to read is still watched, so fixing it triggers a rebuild.
    for (auto& [f, t] : watched) watched_[f] = t;
    return false;
  }
}

bool Program::reloadIfChanged() {
  bool changed = watched_.empty();
  for (auto& [f, t] : watched_) {
    std::error_code ec;
    auto now = fs::last_write_time(f, ec);
    if (!ec && now != t) changed = true;
  }
  if (!changed) return false;
  for (auto& [f, t] : watched_) {
    std::error_code ec;
    auto now = fs::last_write_time(f, ec);
    if (!ec) t = now;  // a failed build is not retried until the next save
  }
  return build();
}

GLint Program::location(std::string_view name) {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const std::string key(name);
  return locations_[key] = glGetUniformLocation(id_, key.c_str());
}

}  // namespace cglab::gl
