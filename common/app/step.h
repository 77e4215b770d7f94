// A chapter step: the lesson. It declares its parameters and AOVs and draws one frame; it knows nothing
// of windows, files, command lines or ImGui. Steps register themselves with CGLAB_STEP(Class).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/gl/mesh.h"
#include "common/gl/program.h"
#include "common/gl/texture.h"
#include "common/params/params.h"
#include "common/scene/camera.h"

namespace cglab {

struct StepInfo {
  std::string id, slug, title;  // "10.1", "procedural_bump", "Procedural bump mapping (过程式凹凸贴图)"
};

// The AOVs of the command-line contract; the index is the `aov` uniform and AOV_* in shaders/common/aov.glsl.
const std::vector<std::string>& aovNames();
int aovIndex(const std::string& name);  // 0 when unknown

// Per-frame event counters written by shaders (shaders/common/counters.glsl): counter k is countEvent(k).
using Counters = std::array<unsigned, 8>;

// A line the step adds to the panel (and bench/metadata), measured from the last frame.
struct Note {
  std::string label, text;
  bool warning = false;
};

// GPU resources shared by the steps of one context: meshes and programs, built on first use and cached.
class Resources {
 public:
  // A mesh cached by key; meshes not used for a frame are released at the next frame's start.
  const gl::Mesh& mesh(const std::string& key, const std::function<MeshData()>& build);
  // A program cached by its stages; its preamble #defines NAME_CHOICE for every enum parameter.
  gl::Program& program(const std::vector<std::string>& stages, const ParamSet& params);
  // The texture of an image parameter (asset name or file), loaded once per value and options. A normal
  // map asset the manifest declares DirectX-style is turned to OpenGL's convention here, a DEM asset reads as
  // its converted 16-bit height map (common/assets/dem.h).
  const gl::Texture& texture(const ParamSet& p, const std::string& param, gl::TextureOptions opt);
  void beginFrame();
  void reloadChanged();                     // hot reload of every program
  std::vector<std::string> errors() const;  // compile errors of the programs used in the last frame
  size_t meshBytes() const, vertices() const, triangles() const;
  size_t textureBytes() const;

 private:
  struct CachedMesh {
    std::unique_ptr<gl::Mesh> mesh;
    bool used = false;
  };
  struct CachedProgram {
    std::unique_ptr<gl::Program> program;
    bool used = false;
  };
  size_t sum(size_t gl::Mesh::*field) const {
    size_t n = 0;
    for (const auto& [k, c] : meshes_) n += c.used ? (*c.mesh).*field : 0;  // this frame's, not the last one's
    return n;
  }
  struct CachedTexture {
    std::unique_ptr<gl::Texture> texture;
    bool used = false;
  };
  std::map<std::string, CachedMesh> meshes_;
  std::map<std::string, CachedTexture> textures_;
  std::map<std::string, CachedProgram> programs_;
};

// What a step sees while it draws one frame.
struct Frame {
  Camera camera;
  int width = 0, height = 0;
  int aov = 0;  // the AOV being captured, 0 for the shaded colour pass
  Resources& gpu;
  // Uses `prog` and uploads every uniform parameter under its own name, the aov index and the
  // textbook's matrices (mv_matrix, proj_matrix, norm_matrix) for `model`.
  void use(gl::Program& prog, const ParamSet& p, const glm::mat4& model) const;
};

class Step {
 public:
  virtual ~Step() = default;
  virtual StepInfo info() const = 0;
  virtual std::vector<ParamDecl> params() const = 0;
  virtual std::vector<std::string> aovs() const = 0;  // the AOVs its shaders write
  virtual void draw(const ParamSet& p, Frame& f) = 0;
  // Measured lines for the panel, from the colour pass's counters.
  virtual std::vector<Note> notes(const ParamSet&, const Counters&) const { return {}; }
};

// The step registry, in id order.
using StepFactory = std::function<std::unique_ptr<Step>()>;
bool registerStep(StepFactory factory);
const std::vector<StepFactory>& steps();
// A step by id ("10.1") or slug; throws InputError listing the steps.
std::unique_ptr<Step> makeStep(const std::string& name);

#define CGLAB_STEP(Class) \
  static const bool Class##_registered = ::cglab::registerStep([] { return std::make_unique<Class>(); })

}  // namespace cglab
