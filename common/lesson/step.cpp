#include "common/lesson/step.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/matrix_inverse.hpp>

#include "common/assets/dem.h"
#include "common/gl/framebuffer.h"
#include "common/gl/tier.h"
#include "common/i18n/text.h"
#include "common/params/numbers.h"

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
// Appends "#define NAME value\n", NAME being the parts joined by '_' in upper case: into a string whose
// capacity stays from frame to frame, so that a cache key costs no allocation
void appendDefine(std::string& out, std::initializer_list<std::string_view> name, std::string_view value) {
  out += "#define ";
  for (auto part = name.begin(); part != name.end(); ++part) {
    if (part != name.begin()) out += '_';
    for (char ch : *part) out += char(std::toupper(static_cast<unsigned char>(ch)));
  }
  out += ' ';
  out += value;
  out += '\n';
}
void appendDefine(std::string& out, std::initializer_list<std::string_view> name, long long value) {
  char digits[24];
  appendDefine(out, name, std::string_view(digits, size_t(std::to_chars(digits, digits + sizeof digits, value).ptr - digits)));
}
}  // namespace

std::vector<size_t> Measured::slots(const std::vector<CounterDecl>& decls) {
  std::vector<size_t> first;
  forEachSlot(decls, [&](const CounterDecl&, size_t slot) { first.push_back(slot); });
  return first;
}

void Measured::tooManySlots(size_t needed) {
  throw std::logic_error("the step's counters need " + std::to_string(needed) + " slots, FrameCounters has " +
                         std::to_string(kCounterSlots));
}

size_t Measured::slot(const std::string& name, CounterDecl::Kind kind) const {
  const auto first = slots(decls_);
  for (size_t k = 0; k < decls_.size(); ++k)
    if (decls_[k].name == name && decls_[k].kind == kind) return first[k];
  throw std::logic_error("no counter '" + name + "' of that kind is declared by the step");
}

bool Measured::counted(const std::string& name) const {
  if (!taken_) return false;
  for (const auto& d : decls_)
    if (d.name == name) return by_ == Counting::Atomics || d.fragmentStage;
  throw std::logic_error("no counter '" + name + "' is declared by the step");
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

Resources::CachedMesh& Resources::cachedMesh(std::string_view key) {
  auto it = meshes_.find(key);
  return it != meshes_.end() ? it->second : meshes_[std::string(key)];
}

// The key: the stages, then the preamble; a program is built only for a key not seen before.
template <class Stages>
gl::Program& Resources::cachedProgram(const Stages& stages, const ParamSet& params) {
  key_.clear();
  for (std::string_view s : stages) key_ += s, key_ += ';';
  const size_t preamble = key_.size();
  for (size_t k = 1; k < aovNames().size(); ++k) appendDefine(key_, {"aov", aovNames()[k]}, k);
  for (const auto& d : params.decls()) {
    for (size_t k = 0; k < d.choices.size(); ++k) appendDefine(key_, {d.name, d.choices[k]}, k);
    // the value under the name in upper case (VIEW beside VIEW_SHADED; a student's `vec2 uv` stays a name): a
    // flag as a GLSL bool, a choice as its index, compared with its names' defines
    if (!d.compiled) continue;
    if (d.type == ParamType::Bool) appendDefine(key_, {d.name}, params.b(d.name) ? "true" : "false");
    else appendDefine(key_, {d.name}, params.i(d.name));
  }
  key_ += frameDefines_;
  auto it = programs_.find(key_);
  if (it == programs_.end()) {
    auto program = std::make_unique<gl::Program>(std::vector<std::string>(stages.begin(), stages.end()), key_.substr(preamble));
    it = programs_.emplace(key_, CachedProgram{std::move(program)}).first;
    ++built_;
  }
  it->second.used = true;
  return *it->second.program;
}

gl::Program& Resources::program(std::initializer_list<std::string_view> stages, const ParamSet& params) {
  return cachedProgram(stages, params);
}
gl::Program& Resources::program(const std::vector<std::string>& stages, const ParamSet& params) {
  return cachedProgram(stages, params);
}

const gl::Texture& Resources::texture(const ParamSet& p, const std::string& param, gl::TextureOptions opt) {
  const std::string& value = p.str(param);
  const Asset* asset = findAsset(value);
  opt.flipGreen = opt.flipGreen || (asset && asset->convention == "dx");
  key_.assign(value) += '|';
  key_ += shortestText(opt.anisotropy) += '|';
  for (bool option : {opt.flipGreen, opt.repeatU, opt.repeatV, opt.unitNormals, opt.normalMap}) key_ += option ? '1' : '0';
  key_ += char('0' + int(opt.min));
  auto it = textures_.find(key_);
  if (it == textures_.end()) {
    const Image img = readImage(resolveImage(param, value));  // a DEM asset reads as its 16-bit PNG
    try {
      it = textures_.emplace(key_, CachedTexture{std::make_unique<gl::Texture>(img, opt), param, value}).first;
      ++built_;
    } catch (const std::invalid_argument& e) {
      throw InputError(trf("%s=%s: %s", param.c_str(), value.c_str(), e.what()));
    }
  }
  it->second.used = true;
  return *it->second.texture;
}

std::vector<Note> Resources::inputNotes() const {
  std::vector<Note> notes;
  for (const auto& [k, c] : textures_)
    if (c.used && c.texture->meanNormalLength >= 0 && !(std::abs(c.texture->meanNormalLength - 1) <= kNormalLengthSlack))
      notes.push_back({c.param, trf("the decoded normals' mean length |2c - 1| is %.3f, a normal map's is 1: is '%s' a "
                                    "colour image or a height map?", c.texture->meanNormalLength, c.value.c_str()), true});
  for (const auto& [k, c] : meshes_)
    if (c.used && c.mesh->uvDegenerateTriangles > 0)
      notes.push_back({"mesh", trf("%zu of %zu triangles have uvs that span no area: their tangents are guessed",
                                   c.mesh->uvDegenerateTriangles, c.mesh->triangles), true});
  return notes;
}

size_t Resources::textureBytes() const {
  size_t n = 0;
  for (const auto& [k, c] : textures_) n += c.used ? c.texture->bytes : 0;  // this frame's, not the last one's
  return n;
}

void Resources::beginPass(bool aovPass, const std::vector<CounterDecl>& counters, int counting) {
  frameDefines_.clear();
  appendDefine(frameDefines_, {"measure"}, counting != kNotCounting);
  appendDefine(frameDefines_, {"aov_pass"}, aovPass);
  if (counting >= 0) {  // per pixel: counter k is component k mod 4 of group k / 4
    appendDefine(frameDefines_, {"count", "group"}, counting);
    for (size_t k = 0; k < counters.size(); ++k) appendDefine(frameDefines_, {"count", counters[k].name}, k);
    // in every stage, so that a fragment shader that counts nothing (10.2's frame lines) writes its zero
    // counts too, not whatever its second output would hold
    frameDefines_ += "#include \"common/counters.glsl\"\n";
  } else {
    Measured::forEachSlot(counters,
                          [&](const CounterDecl& c, size_t slot) { appendDefine(frameDefines_, {"count", c.name}, slot); });
  }
}

void Resources::beginFrame(bool aovPass, const std::vector<CounterDecl>& counters, int counting) {
  beginPass(aovPass, counters, counting);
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

Frame::Scissor::Scissor(int x, int w, int h) : height(h) {
  glEnable(GL_SCISSOR_TEST);
  columns(x, w);
}
void Frame::Scissor::columns(int x, int w) const { glScissor(x, 0, w, height); }
Frame::Scissor::~Scissor() { glDisable(GL_SCISSOR_TEST); }

void Frame::drawDivider(int divider) const {
  const float white[] = {1, 1, 1, 1};
  glScissor(divider - 1, 0, 2, height);
  if (aov == 0) glClearBufferfv(GL_COLOR, 0, white);
}

std::vector<float> Frame::subPass(const ParamSet& p, int w, int h, const std::function<void(Frame&)>& draw) const {
  GLint fbo = 0, counters = 0, viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
  glGetIntegerv(GL_VIEWPORT, viewport);
  // With atomics the nested pass counts into a scratch buffer, not into the frame's counters; per pixel its
  // target has no counts attachment, so what it counts goes nowhere.
  const bool atomics = countingOfThisGl() == Counting::Atomics;
  GLuint scratch = 0;
  if (atomics) {
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, 0, &counters);
    glGenBuffers(1, &scratch);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, scratch);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(Counters), nullptr, GL_DYNAMIC_DRAW);
  }
  gl::Framebuffer target(w, h, gl::ColorFormat::Float);
  target.bind();
  target.clear();
  Frame nested{orbitCamera(p, float(w) / float(h)), w, h, 0, gpu, measured, {}};
  draw(nested);
  std::vector<float> colour = target.readColorFloat();
  if (atomics) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, GLuint(counters));
    glDeleteBuffers(1, &scratch);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(fbo));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  return colour;
}

Counting countingOfThisGl() { return gl::capabilities().storageBuffers ? Counting::Atomics : Counting::PerPixel; }
const char* countingName(Counting c) { return c == Counting::Atomics ? "atomics" : "per visible pixel"; }

const std::vector<CounterDecl>& Step::counters() const {
  static const std::vector<CounterDecl> none;
  return none;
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
  throw InputError(trf("unknown step '%s'; steps: %s (see `cglab list`)", name.c_str(), known.c_str()));
}

}  // namespace cglab
