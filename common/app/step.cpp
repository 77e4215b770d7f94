#include "common/app/step.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/matrix_inverse.hpp>

#include "common/assets/dem.h"
#include "common/gl/framebuffer.h"

namespace cglab {

const std::vector<std::string>& aovNames() {
  static const std::vector<std::string> names = {"",         "normal",   "geonormal", "tangent", "bitangent",
                                                 "position", "eyepos",   "uv",        "height"};
  return names;
}

int aovIndex(const std::string& name) {
  const auto& n = aovNames();
  auto it = std::find(n.begin() + 1, n.end(), name);
  return it == n.end() ? 0 : int(it - n.begin());
}

namespace {
std::string defineLine(std::string name, const std::string& value) {  // "#define NAME value", the name in upper case
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::toupper(ch); });
  return "#define " + name + " " + value + "\n";
}
std::string defineLine(const std::string& name, size_t value) { return defineLine(name, std::to_string(value)); }
}  // namespace

std::vector<size_t> Measured::slots(const std::vector<CounterDecl>& decls) {
  std::vector<size_t> first;
  size_t next = 0;
  for (const auto& d : decls) {
    first.push_back(next);
    next += d.kind == CounterDecl::Sum ? 2 : 1;
  }
  if (next > kCounterSlots)
    throw std::logic_error("the step's counters need " + std::to_string(next) + " slots, FrameCounters has " +
                           std::to_string(kCounterSlots));
  return first;
}

size_t Measured::slot(const std::string& name, CounterDecl::Kind kind) const {
  const auto first = slots(decls_);
  for (size_t k = 0; k < decls_.size(); ++k)
    if (decls_[k].name == name && decls_[k].kind == kind) return first[k];
  throw std::logic_error("no counter '" + name + "' of that kind is declared by the step");
}

unsigned Measured::events(const std::string& name) const { return taken_ ? raw_[slot(name, CounterDecl::Events)] : 0; }

double Measured::sum(const std::string& name) const {  // slot k: the 2^-32 part, k+1: the integer part
  if (!taken_) return 0;
  const size_t k = slot(name, CounterDecl::Sum);
  return raw_[k + 1] + raw_[k] * std::ldexp(1.0, -32);
}

double Measured::max(const std::string& name) const {  // counters.glsl stores the float's bits
  if (!taken_) return 0;
  float x;
  std::memcpy(&x, &raw_[slot(name, CounterDecl::Max)], sizeof x);
  return x;
}

double Measured::mean(const std::string& sumName, const std::string& eventsName) const {
  const unsigned n = events(eventsName);
  return n ? sum(sumName) / n : 0.0;
}

const gl::Mesh& Resources::mesh(const std::string& key, const std::function<MeshData()>& build) {
  CachedMesh& c = meshes_[key];
  if (!c.mesh) c.mesh = std::make_unique<gl::Mesh>(build());
  c.used = true;
  return *c.mesh;
}

gl::Program& Resources::program(const std::vector<std::string>& stages, const ParamSet& params) {
  std::string key, preamble;
  for (const auto& s : stages) key += s + ";";
  for (size_t k = 1; k < aovNames().size(); ++k) preamble += defineLine("AOV_" + aovNames()[k], k);
  for (const auto& d : params.decls()) {
    for (size_t k = 0; k < d.choices.size(); ++k) preamble += defineLine(d.name + "_" + d.choices[k], k);
    // the value under the name in upper case (VIEW beside VIEW_SHADED; a student's `vec2 uv` stays a name): a
    // flag as a GLSL bool, a choice as its index, compared with its names' defines
    if (d.compiled)
      preamble += defineLine(d.name, d.type == ParamType::Bool ? (params.b(d.name) ? "true" : "false")
                                                               : std::to_string(params.i(d.name)));
  }
  preamble += frameDefines_;
  CachedProgram& c = programs_[key + preamble];
  if (!c.program) c.program = std::make_unique<gl::Program>(stages, preamble);
  c.used = true;
  return *c.program;
}

const gl::Texture& Resources::texture(const ParamSet& p, const std::string& param, gl::TextureOptions opt) {
  const std::string value = p.str(param);
  const Asset* asset = findAsset(value);
  opt.flipGreen = opt.flipGreen || (asset && asset->convention == "dx");
  const std::string key = value + "|" + std::to_string(int(opt.min)) + "|" + std::to_string(opt.anisotropy) +
                          "|" + std::to_string(opt.flipGreen) + std::to_string(opt.repeatU) + std::to_string(opt.repeatV) +
                          std::to_string(opt.unitNormals) + std::to_string(opt.normalMap);
  auto it = textures_.find(key);
  if (it == textures_.end()) {
    const Image img = readImage(resolveImage(param, value));  // a DEM asset reads as its 16-bit PNG
    try {
      it = textures_.emplace(key, CachedTexture{std::make_unique<gl::Texture>(img, opt)}).first;
    } catch (const std::invalid_argument& e) {
      throw InputError(param + "=" + value + ": " + e.what());
    }
  }
  it->second.used = true;
  return *it->second.texture;
}

size_t Resources::textureBytes() const {
  size_t n = 0;
  for (const auto& [k, c] : textures_) n += c.used ? c.texture->bytes : 0;  // this frame's, not the last one's
  return n;
}

void Resources::beginFrame(bool measure, bool aovPass, const std::vector<CounterDecl>& counters) {
  frameDefines_ = defineLine("measure", measure) + defineLine("aov_pass", aovPass);
  const auto slots = Measured::slots(counters);
  for (size_t k = 0; k < counters.size(); ++k) frameDefines_ += defineLine("count_" + counters[k].name, slots[k]);
  std::erase_if(meshes_, [](const auto& kv) { return !kv.second.used; });
  std::erase_if(textures_, [](const auto& kv) { return !kv.second.used; });
  for (auto& [k, c] : meshes_) c.used = false;
  for (auto& [k, c] : textures_) c.used = false;
  for (auto& [k, c] : programs_) c.used = false;
}

bool Resources::reloadChanged() {
  bool changed = false;
  for (auto& [k, c] : programs_) {
    const std::string error = c.program->error();
    changed |= c.program->reloadIfChanged() || c.program->error() != error;
  }
  return changed;
}

std::vector<std::string> Resources::errors() const {
  std::vector<std::string> e;
  for (const auto& [k, c] : programs_)
    if (c.used && !c.program->error().empty()) e.push_back(c.program->error());
  return e;
}

size_t Resources::meshBytes() const { return sum(&gl::Mesh::bytes); }
size_t Resources::vertices() const { return sum(&gl::Mesh::vertices); }
size_t Resources::triangles() const { return sum(&gl::Mesh::triangles); }

void Frame::use(gl::Program& prog, const ParamSet& p, const glm::mat4& model) const {
  prog.use();
  for (const auto& d : p.decls()) {
    if (!d.uniform) continue;
    const auto& v = p.value(d.name);
    switch (d.type) {
      case ParamType::Float: prog.set(d.name, float(v[0])); break;
      case ParamType::Vec3: prog.set(d.name, glm::vec3(v[0], v[1], v[2])); break;
      default: prog.set(d.name, int(v[0])); break;
    }
  }
  const glm::mat4 mv = camera.view * model;
  prog.set("mv_matrix", mv);
  prog.set("proj_matrix", camera.proj);
  prog.set("norm_matrix", glm::inverseTranspose(mv));
  prog.set("aov", aov);
}

void Frame::split(int divider, const std::function<void()>& left, const std::function<void()>& right) const {
  if (divider >= width) return left();
  if (divider <= 0) return right();
  struct ScissorOff {  // also when a side throws (a bad map): a scissor left on clips every later frame
    ~ScissorOff() { glDisable(GL_SCISSOR_TEST); }
  } off;
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, divider, height);
  left();
  glScissor(divider, 0, width - divider, height);
  right();
  const float white[] = {1, 1, 1, 1};
  glScissor(divider - 1, 0, 2, height);
  if (aov == 0) glClearBufferfv(GL_COLOR, 0, white);
}

std::vector<float> Frame::subPass(const ParamSet& p, int w, int h, const std::function<void(Frame&)>& draw) const {
  GLint fbo = 0, counters = 0, viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, 0, &counters);
  gl::Framebuffer target(w, h, gl::ColorFormat::Float);
  GLuint scratch = 0;  // the nested pass counts into this, not into the frame's counters
  glCreateBuffers(1, &scratch);
  glNamedBufferStorage(scratch, sizeof(Counters), nullptr, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, scratch);
  target.bind();
  target.clear();
  Frame nested{orbitCamera(p, float(w) / float(h)), w, h, 0, gpu, measured, {}};
  draw(nested);
  std::vector<float> colour = target.readColorFloat();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, GLuint(counters));
  glDeleteBuffers(1, &scratch);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(fbo));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  return colour;
}

std::vector<StepFactory>& registry() {
  static std::vector<StepFactory> r;
  return r;
}

bool registerStep(StepFactory factory) {
  auto& r = registry();
  r.push_back(std::move(factory));
  std::sort(r.begin(), r.end(), [](const StepFactory& a, const StepFactory& b) { return a()->info().id < b()->info().id; });
  return true;
}

const std::vector<StepFactory>& steps() { return registry(); }

std::unique_ptr<Step> makeStep(const std::string& name) {
  std::string known;
  for (const auto& f : steps()) {
    auto s = f();
    const StepInfo i = s->info();
    if (i.id == name || i.slug == name) return s;
    known += (known.empty() ? "" : ", ") + i.id + " (" + i.slug + ")";
  }
  throw InputError("unknown step '" + name + "'; steps: " + known + " (see `cglab list`)");
}

}  // namespace cglab
