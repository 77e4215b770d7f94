// A chapter step: the lesson. It declares its parameters and AOVs and draws one frame; it knows nothing
// of windows, files, command lines or ImGui. Steps register themselves with CGLAB_STEP(Class).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/gl/mesh.h"
#include "common/gl/program.h"
#include "common/gl/texture.h"
#include "common/i18n/text.h"
#include "common/params/params.h"
#include "common/scene/camera.h"

namespace cglab {

struct StepInfo {
  std::string id, slug, title;  // "10.1", "procedural_bump", "Procedural bump mapping (过程式凹凸贴图)"
};

// The AOVs of the command-line contract; the index is the `aov` uniform and AOV_* in shaders/common/aov.glsl.
const std::vector<std::string>& aovNames();
int aovIndex(const std::string& name);  // 0 when unknown

// A per-frame counter a step's shaders write (shaders/common/counters.glsl), declared once by the step: the
// framework numbers the counters, defines COUNT_<NAME> in every program of the step, and decodes the values.
struct CounterDecl {
  enum Kind {
    Events,  // countEvent(COUNT_X): how many times it happened
    Sum,     // countSum(COUNT_X, x >= 0): a 64-bit fixed-point sum, exact to 2^-32 per term (two slots)
    Max,     // countMax(COUNT_X, x >= 0): the largest value (NaN wins, so a NaN is never hidden)
  };
  std::string name;  // lower case, as in the shader's COUNT_NAME
  Kind kind;
  std::string meaning;
  bool fragmentStage = true;  // counted in a fragment shader, so also where counting is per pixel
};

// How a measured frame counts (shaders/common/counters.glsl): with GL 4.3's storage buffers, atomics count
// every fragment shaded and every stage; without them (GL 4.1, OpenGL ES 3.0) each pixel's visible fragment
// writes its counts into a float target that the CPU sums, four counters a pass, fragment stage only.
enum class Counting { Atomics, PerPixel };
Counting countingOfThisGl();
const char* countingName(Counting c);  // "atomics", "per visible pixel": in render --counters and the frame log
constexpr size_t kCounterSlots = 16;  // FrameCounters in counters.glsl
using Counters = std::array<unsigned, kCounterSlots>;

// What a step's draw() recorded of one frame for its notes (Frame::drawn): a value of the step's own type,
// held in place. Like std::any, but a frame never allocates to record its value (std::any keeps only values
// of one pointer's size out of the heap): a value must fit kBytes (a step whose record holds text keeps it
// behind a shared_ptr, made when it changes).
class FrameRecord {
 public:
  static constexpr size_t kBytes = 96;
  FrameRecord() = default;
  template <class T, class V = std::decay_t<T>, class = std::enable_if_t<!std::is_same_v<V, FrameRecord>>>
  FrameRecord(T&& value) {  // NOLINT: implicit, as `f.drawn = MyRecord{...}` reads
    static_assert(sizeof(V) <= kBytes && alignof(V) <= alignof(std::max_align_t), "a record fits FrameRecord::kBytes");
    new (bytes_) V(std::forward<T>(value));
    ops_ = &kOps<V>;
  }
  FrameRecord(const FrameRecord& o) { copyFrom(o); }
  FrameRecord& operator=(const FrameRecord& o) {
    if (this != &o) reset(), copyFrom(o);
    return *this;
  }
  ~FrameRecord() { reset(); }
  // The value when it is a T, else nullptr (nothing recorded, or another type)
  template <class T>
  const T* get() const {
    return ops_ == &kOps<T> ? std::launder(reinterpret_cast<const T*>(bytes_)) : nullptr;
  }

 private:
  struct Ops {
    void (*copy)(void* to, const void* from);
    void (*destroy)(void* value);
  };
  template <class T>
  static constexpr Ops kOps = {[](void* to, const void* from) { new (to) T(*static_cast<const T*>(from)); },
                               [](void* value) { static_cast<T*>(value)->~T(); }};
  void copyFrom(const FrameRecord& o) {
    if (o.ops_) o.ops_->copy(bytes_, o.bytes_);
    ops_ = o.ops_;
  }
  void reset() {
    if (ops_) ops_->destroy(bytes_);
    ops_ = nullptr;
  }
  alignas(std::max_align_t) std::byte bytes_[kBytes];
  const Ops* ops_ = nullptr;
};

// The counters of one measured frame, decoded by name, with the step's record of what that frame drew
// (Frame::drawn): the notes describe the frame the counters came from, not whichever frame came last.
class Measured {
 public:
  Measured() = default;  // no frame: nothing measured, nothing drawn
  explicit Measured(FrameRecord drawn) : drawn_(std::move(drawn)) {}  // a frame drawn without measuring
  Measured(std::vector<CounterDecl> decls, const Counters& raw, FrameRecord drawn, Counting by = Counting::Atomics)
      : decls_(std::move(decls)), raw_(raw), taken_(true), by_(by), drawn_(std::move(drawn)) {}
  bool taken() const { return taken_; }  // false: no frame was measured (every value reads 0)
  Counting countedBy() const { return by_; }
  // Whether the counter has a value: measured, and counted the way this frame counted (a counter of another
  // stage than the fragment's is not counted per pixel, and reads 0)
  bool counted(const std::string& name) const;
  // The record the step's draw() left in Frame::drawn, or nullptr when there is none (no frame yet)
  template <class T>
  const T* drawn() const {
    return drawn_.get<T>();
  }
  unsigned events(const std::string& name) const;
  double sum(const std::string& name) const;
  double max(const std::string& name) const;
  double mean(const std::string& sumName, const std::string& eventsName) const;  // 0 when no events
  const Counters& raw() const { return raw_; }
  // The first counter slot of each declared counter, in declaration order; throws std::logic_error when the
  // declarations need more than kCounterSlots slots.
  static std::vector<size_t> slots(const std::vector<CounterDecl>& decls);
  // The same numbering, without a vector: visit(decl, its first slot) for each (a sum takes two slots).
  template <class Visit>
  static void forEachSlot(const std::vector<CounterDecl>& decls, Visit&& visit) {
    size_t next = 0;
    for (const auto& d : decls) visit(d, next), next += d.kind == CounterDecl::Sum ? 2 : 1;
    if (next > kCounterSlots) tooManySlots(next);
  }

 private:
  size_t slot(const std::string& name, CounterDecl::Kind kind) const;
  [[noreturn]] static void tooManySlots(size_t needed);
  std::vector<CounterDecl> decls_;
  Counters raw_{};
  bool taken_ = false;
  Counting by_ = Counting::Atomics;
  FrameRecord drawn_;
};

// A line the step adds to the panel (and bench/metadata), measured from the last frame.
struct Note {
  std::string label, text;
  bool warning = false;
};

// GPU resources shared by the steps of one context: meshes and programs, built on first use and cached.
class Resources {
 public:
  // A mesh cached by key, built by build() when the key is new; meshes not used for a frame are released at
  // the next frame's start.
  template <class Build>
  const gl::Mesh& mesh(std::string_view key, Build&& build) {
    CachedMesh& c = cachedMesh(key);
    if (!c.mesh) c.mesh = std::make_unique<gl::Mesh>(build()), ++built_;
    c.used = true;
    return *c.mesh;
  }
  // The same, the key given as its parts ({"plane", mode}: "plane mikktspace"), joined without allocating.
  template <class Build>
  const gl::Mesh& mesh(std::initializer_list<std::string_view> key, Build&& build) {
    key_.clear();
    for (std::string_view part : key) key_ += key_.empty() ? "" : " ", key_ += part;
    return mesh(std::string_view(key_), std::forward<Build>(build));
  }
  // A program cached by its stages; its preamble #defines NAME_CHOICE for every enum parameter, COUNT_NAME for
  // every counter of the step drawn, and MEASURE 1 in a pass that counts, else 0 (counters.glsl: no counting).
  gl::Program& program(std::initializer_list<std::string_view> stages, const ParamSet& params);
  gl::Program& program(const std::vector<std::string>& stages, const ParamSet& params);
  // The texture of an image parameter (asset name or file), loaded once per value and options. A normal
  // map asset the manifest declares DirectX-style is turned to OpenGL's convention here, a DEM asset reads as
  // its converted 16-bit height map (common/assets/dem.h).
  const gl::Texture& texture(const ParamSet& p, const std::string& param, gl::TextureOptions opt);
  // Which programs a pass takes: `aovPass` (a shaded frame's program has no AOV output: the varyings only AOVs
  // read are not interpolated) and how it counts `counters`: kNotCounting, kAtomics, or per pixel the group
  // of four counters numbered `counting` (COUNT_GROUP).
  static constexpr int kNotCounting = -2, kAtomics = -1;
  void beginPass(bool aovPass, const std::vector<CounterDecl>& counters, int counting);
  // A frame begins: what the last one did not use is released, then its first pass.
  void beginFrame(bool aovPass, const std::vector<CounterDecl>& counters, int counting);
  bool reloadChanged();  // hot reload of every program; true when one was rebuilt or its error changed
  // What the inputs of the last frame hold that is legal but likely wrong, said with the number: a normal map
  // whose decoded normals are far from unit length (a colour image, a height map), a mesh file with triangles
  // whose uvs span no area. Empty for the chapter's own assets.
  std::vector<Note> inputNotes() const;
  // How far a normal map's mean decoded length may be from 1 unnoticed: an 8-bit map's rounding moves it by
  // under 0.01, lossy compression by a few hundredths; a colour image is off by tenths (docs/architecture.md)
  static constexpr double kNormalLengthSlack = 0.1;
  std::vector<std::string> errors() const;  // compile errors of the programs used in the last frame
  size_t meshBytes() const, vertices() const, triangles() const;
  size_t textureBytes() const;
  // How many meshes, programs and maps were built or read so far: a frame that built one took longer for it
  size_t built() const { return built_; }

 private:
  struct CachedMesh {
    std::unique_ptr<gl::Mesh> mesh;
    bool used = false;
  };
  CachedMesh& cachedMesh(std::string_view key);
  template <class Stages>
  gl::Program& cachedProgram(const Stages& stages, const ParamSet& params);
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
    std::string param, value;  // read for
    bool used = false;
  };
  std::map<std::string, CachedMesh, std::less<>> meshes_;
  std::map<std::string, CachedTexture, std::less<>> textures_;
  std::map<std::string, CachedProgram, std::less<>> programs_;
  std::string frameDefines_;  // MEASURE and COUNT_* of the frame being drawn
  size_t built_ = 0;
  std::string key_;           // a cache key being built: its capacity stays, so a frame's lookups allocate nothing
};

// What a step sees while it draws one frame.
struct Frame {
  Camera camera;
  int width = 0, height = 0;
  int aov = 0;  // the AOV being captured, 0 for the shaded colour pass
  Resources& gpu;
  bool measured = false;  // this pass counts (its programs have MEASURE 1)
  // What the step chose while drawing that its notes tell (the mesh, the view's scale), as a value of the
  // step's own type: the framework keeps it with the frame's counters and hands both to notes()
  FrameRecord drawn;
  // Uses `prog` and uploads every uniform parameter under its own name, the aov index and the
  // textbook's matrices (mv_matrix, proj_matrix, norm_matrix) for `model`.
  void use(gl::Program& prog, const ParamSet& p, const glm::mat4& model) const;
  // A split view: `left` draws the columns left of `divider`, `right` the rest, a 2-pixel white line between
  // them in the colour pass. divider <= 0 or >= width draws one side only.
  template <class Left, class Right>
  void split(int divider, Left&& left, Right&& right) const {
    if (divider >= width) return left();
    if (divider <= 0) return right();
    const Scissor scissor(0, divider, height);
    left();
    scissor.columns(divider, width - divider);
    right();
    drawDivider(divider);
  }
  // A pass nested in this frame: `draw` into a w × h RGBA32F framebuffer of its own, seen by the orbit camera
  // of `p`, counting into a counter buffer of its own; this frame's framebuffer, viewport and counters are
  // put back after. Returns its colour, top row first.
  std::vector<float> subPass(const ParamSet& p, int w, int h, const std::function<void(Frame&)>& draw) const;

 private:
  struct Scissor {  // the columns drawn into; off again also when a side throws (a bad map): one left on clips
    Scissor(int x, int w, int height);  // every later frame
    void columns(int x, int w) const;
    ~Scissor();
    int height;
  };
  void drawDivider(int divider) const;  // the white line, in the colour pass
};

class Step {
 public:
  virtual ~Step() = default;
  virtual StepInfo info() const = 0;
  virtual std::vector<ParamDecl> params() const = 0;
  virtual std::vector<std::string> aovs() const = 0;  // the AOVs its shaders write
  virtual void draw(const ParamSet& p, Frame& f) = 0;
  // The counters its shaders write (none by default), declared once: a static list.
  virtual const std::vector<CounterDecl>& counters() const;
  // Lines for the panel about one colour pass: its parameters, its counters (all 0 when it was not measured)
  // and what its draw() recorded in Frame::drawn (m.drawn<T>(), nullptr before any frame).
  virtual std::vector<Note> notes(const ParamSet&, const Measured&) const { return {}; }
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
