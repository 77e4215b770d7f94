// Step 10.4: mipmapping normal maps (法线贴图的多级渐远纹理).
// The lecture: a normal map, like any texture, aliases when minified, and "although hard to see in a still
// image", the sphere without mipmapping shimmers. Here a normal-mapped plane recedes to the horizon under a
// far moon while the camera glides forward (`time`, `speed`), so the minification is strong and moving.
// Tweak: `mip` (none, nearest, trilinear, anisotropic with `aniso`, toksvig), `shininess` (the mip chain's
// bias grows with it), `split` and `mip_right` (two modes side by side; drag the divider), `view` (the mip
// level read, |N| before normalizing, Toksvig's factor), `measure` (flicker, PSNR and bias of every mode
// against an 8×8 supersampled reference, in the panel).
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "common/lesson/step.h"
#include "common/gl/framebuffer.h"
#include "common/measure/shimmer.h"
#include "common/scene/lighting.h"
#include "tangent_frames.h"

namespace cglab {

namespace {
const std::vector<std::string> kModes = {"none", "nearest", "trilinear", "anisotropic", "toksvig"};
constexpr float kPlaneSize = 400;         // reaches 200 units ahead, 0.2° below the horizon
const glm::vec3 kMoonCentre(0, 7, -150);  // far: its visible half of the map, 512 texels, spans ~100 px at 720p
constexpr float kMoonRadius = 8;
const SequenceSpec kPanelSpec{160, 90, 8, 1.0 / 30, 8};  // the panel's measurement: 1.2-1.8 s on llvmpipe
}  // namespace

class Mipmapping : public Step {
 public:
  StepInfo info() const override { return {"10.4", "mipmapping", "Mipmapping normal maps (法线贴图的多级渐远纹理)"}; }

  std::vector<ParamDecl> params() const override {
    std::vector<ParamDecl> p = {
        ParamDecl::choice("mip", "none", kModes,
                          "minification: none (GL_LINEAR, no mip chain), nearest mip, trilinear, anisotropic, "
                          "trilinear with Toksvig's shininess"),
        ParamDecl::integer("aniso", 16, 1, 16, "", "anisotropic filtering degree (mip = anisotropic)"),
        ParamDecl::real("shininess", 64, 1, 1000, "", "the lecture's material shininess (exponent 3×)").log(),
        ParamDecl::real("split", 0.5, 0, 1, "", "the divider: `mip` left of it, `mip_right` right of it").cpuOnly(),
        ParamDecl::choice("mip_right", "trilinear", kModes, "minification right of the divider").cpuOnly(),
        ParamDecl::choice("view", "shaded", {"shaded", "mip_level", "normal_length", "toksvig_factor"},
                          "shaded; the mip level read (a colour a level); |N| of the filtered map before "
                          "normalizing (grey); Toksvig's factor (grey)"),
        ParamDecl::real("time", 0, 0, 3600, "s", "time of the camera's glide (render --frames advances it)").cpuOnly(),
        ParamDecl::real("speed", 0.05, 0, 5, "units/s", "the camera's speed forward over the plane").cpuOnly(),
        ParamDecl::real("tile", 0.25, 0.1, 10, "units", "the plane's size of one repeat of the map").log().cpuOnly(),
        ParamDecl::file("normal_map", ParamType::Image, "stone_normal", "the plane's normal map, RGB = (N+1)/2"),
        ParamDecl::file("moon_map", ParamType::Image, "moon_normals", "the moon's normal map, equirectangular"),
        ParamDecl::flag("measure", false, "measure every mode against the 8×8 supersampled reference (~2 s)")
            .cpuOnly(),
    };
    for (auto& d : tangentFrameParams()) p.push_back(d);
    for (auto d : adsParams()) {
      if (d.name == "light_pos") d.def = {0, 20, -40};  // ahead, 27° up: its highlight lies on the distant plane
      if (d.name == "material") d.def = {1, 0, 0};      // silver: a white highlight
      p.push_back(d);
    }
    for (auto& d : cameraParams(0, 12, 3)) p.push_back(d);
    return p;
  }

  std::vector<std::string> aovs() const override {
    return {"normal", "geonormal", "tangent", "bitangent", "position", "eyepos", "uv"};
  }

  // The scene once, or twice side by side: the same view, `mip` left of the divider, `mip_right` right of it.
  void draw(const ParamSet& p, Frame& f) override {
    if (p.b("measure") && f.aov == 0) f.drawn = measureModes(p, f);
    right_ = p;  // assigned over the last frame's copy: the same step's parameters reuse its memory
    right_.setValue("mip", p.value("mip_right"));  // the same choices
    f.split(int(std::lround(p.f("split") * f.width)), [&] { drawScene(p, f); }, [&] { drawScene(right_, f); });
  }

  // Means over the frame (both sides of the divider), then with `measure` a line per mode.
  const std::vector<CounterDecl>& counters() const override {
    static const std::vector<CounterDecl> declared = {
        {"fragments", CounterDecl::Events, "fragments shaded"},
        tangentFallbackCounter(),
        {"level", CounterDecl::Sum, "Σ mip level read from the normal map"},
        {"length", CounterDecl::Sum, "Σ |N| of the filtered map before normalizing"},
        {"toksvig", CounterDecl::Events, "fragments shaded with Toksvig's factor"},
        {"factor", CounterDecl::Sum, "Σ Toksvig's factor ft"},
    };
    return declared;
  }

  std::vector<Note> notes(const ParamSet& p, const Measured& m) const override {
    const std::string level = trf("%.2f (mean over %u fragments)", m.mean("level", "fragments"), m.events("fragments"));
    const std::string length = trf("%.3f (mean; 1 = no spread)", m.mean("length", "fragments"));
    const std::string factor = trf("%.3f (mean over %u fragments)", m.mean("factor", "toksvig"), m.events("toksvig"));
    const std::string fallback = trf("%u fragments", m.events("fallback"));
    std::vector<Note> n = {{"mip level read", level}, {"|N| before normalizing", length}};
    if (m.events("toksvig")) n.push_back({"Toksvig factor ft", factor});
    n.push_back({"zero-length tangent fallback", fallback, m.events("fallback") > 0});
    const auto* modes = m.drawn<std::shared_ptr<const ModesMeasured>>();
    if (!p.b("measure") || !modes) return n;
    for (const auto& r : (*modes)->rows) {
      const std::string flicker =
          r.error.referenceFlicker > 0 ? trf("%.2f× ref", r.error.flickerRatio()) : tr("- (no motion)");
      n.push_back({r.value, trf("flicker %s, PSNR %.1f dB, bias %+.1f %%, %.2f ms, %zu KiB", flicker.c_str(),
                                r.error.psnrMean, r.error.biasPercent, r.msPerFrame, (*modes)->bytes.at(r.value) / 1024)});
    }
    return n;
  }

 private:
  // The sampler of `mip`; the moon's equirectangular map clamps at the poles.
  static gl::TextureOptions textureOptions(const ParamSet& p, bool moon) {
    const std::string& m = p.choice("mip");
    gl::TextureOptions o;
    o.repeatV = !moon;
    o.min = m == "none" ? gl::MinFilter::Linear : m == "nearest" ? gl::MinFilter::NearestMip : gl::MinFilter::Trilinear;
    o.anisotropy = m == "anisotropic" ? float(p.i("aniso")) : 1.0f;
    o.unitNormals = true;  // Toksvig reads |N| and every mode samples the same texels
    o.normalMap = true;
    return o;
  }

  void drawScene(const ParamSet& p, Frame& f) {
    const std::string& mode = p.choice("tangents");
    const gl::Mesh& plane = f.gpu.mesh({"mip-plane", mode}, [&] {
      return withTangents(planeGrid(kPlaneSize, 2, Position | Normal | UV | Tangent), mode);
    });
    const gl::Mesh& moon = f.gpu.mesh({"mip-moon", mode}, [&] { return sphereWithTangents(96, mode); });
    gl::Program& prog =
        f.gpu.program({"10_surface_detail/normal_mapping.vert", "10_surface_detail/mipmapping.frag"}, p);
    if (!prog.ok()) return;
    // the camera glides forward: the plane slides toward it by speed·time, wrapped to one repeat of the map
    // (the map tiles, so the wrap is invisible); the moon and the light, far away, stay where they are
    const double tile = p.f("tile"), shift = std::fmod(p.f("speed") * p.f("time"), tile);
    f.use(prog, p, glm::translate(glm::mat4(1), glm::vec3(0, 0, float(shift))));
    uploadAds(prog, p, f.camera.view);
    prog.set("tiling", glm::vec2(float(kPlaneSize / tile)));
    f.gpu.texture(p, "normal_map", textureOptions(p, false)).bind(0);
    plane.draw();
    f.use(prog, p, glm::scale(glm::translate(glm::mat4(1), kMoonCentre), glm::vec3(kMoonRadius)));
    prog.set("tiling", glm::vec2(1));
    f.gpu.texture(p, "moon_map", textureOptions(p, true)).bind(0);
    moon.draw();
  }

  // The panel's measurement of every mode (the frame's Frame::drawn with `measure`), for the parameters in key.
  struct ModesMeasured {
    std::string key;
    std::vector<SweepRow> rows;
    std::map<std::string, size_t> bytes;  // each mode's two textures
  };
  // Runs inside the frame being drawn, in nested passes (Frame::subPass); redone when a parameter that changes
  // the picture changes, else the latest is shown again.
  std::shared_ptr<const ModesMeasured> measureModes(const ParamSet& p, Frame& f) {
    std::string key;
    for (const auto& [k, v] : p.texts())
      if (k != "split" && k != "mip" && k != "mip_right" && k != "view") key += k + "=" + v + ";";
    if (latest_ && latest_->key == key) return latest_;
    auto m = std::make_shared<ModesMeasured>();
    m->key = key;
    for (const auto& mode : kModes) {  // first, as they throw for a bad map: nothing below needs undoing then
      ParamSet q = p;
      q.set("mip", mode);
      m->bytes[mode] = f.gpu.texture(q, "normal_map", textureOptions(q, false)).bytes +
                       f.gpu.texture(q, "moon_map", textureOptions(q, true)).bytes;
    }
    auto render = [&](const ParamSet& q, int w, int h) { return f.subPass(q, w, h, [&](Frame& n) { draw(q, n); }); };
    m->rows = shimmerSweep(render, p, {"split=1", "measure=0", "view=shaded"}, "mip", kModes, {"mip=none"}, kPanelSpec);
    return latest_ = std::move(m);
  }
  std::shared_ptr<const ModesMeasured> latest_;
  ParamSet right_;  // the frame's parameters with mip = mip_right: the right of the divider
};

CGLAB_STEP(Mipmapping);

}  // namespace cglab
