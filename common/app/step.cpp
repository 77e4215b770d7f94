#include "common/app/step.h"

#include <algorithm>
#include <cctype>

#include <glm/gtc/matrix_inverse.hpp>

#include "common/assets/dem.h"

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

const gl::Mesh& Resources::mesh(const std::string& key, const std::function<MeshData()>& build) {
  CachedMesh& c = meshes_[key];
  if (!c.mesh) c.mesh = std::make_unique<gl::Mesh>(build());
  c.used = true;
  return *c.mesh;
}

gl::Program& Resources::program(const std::vector<std::string>& stages, const ParamSet& params) {
  std::string key, preamble;
  for (const auto& s : stages) key += s + ";";
  auto define = [&preamble](std::string name, size_t value) {
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::toupper(ch); });
    preamble += "#define " + name + " " + std::to_string(value) + "\n";
  };
  for (size_t k = 1; k < aovNames().size(); ++k) define("AOV_" + aovNames()[k], k);
  for (const auto& d : params.decls())
    for (size_t k = 0; k < d.choices.size(); ++k) define(d.name + "_" + d.choices[k], k);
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

void Resources::beginFrame() {
  std::erase_if(meshes_, [](const auto& kv) { return !kv.second.used; });
  std::erase_if(textures_, [](const auto& kv) { return !kv.second.used; });
  for (auto& [k, c] : meshes_) c.used = false;
  for (auto& [k, c] : textures_) c.used = false;
  for (auto& [k, c] : programs_) c.used = false;
}

void Resources::reloadChanged() {
  for (auto& [k, c] : programs_) c.program->reloadIfChanged();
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
