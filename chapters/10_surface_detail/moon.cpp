// Step 10.3: the moon (月球例子).
// The lecture's example: the sphere with the moon's texture, the same sphere with a normal map, then both,
// fragColor = global.ambient + texel·(ambient + diffuse·max(cosθ,0) + specular·pow(max(cosφ,0), shininess)),
// lit from the left and from the right.
// Tweak: `mode` (the lecture's three pictures), `light` (one slider: −90° from the left, +90° from the right),
// `normal_map` (Stellarium's moon_normals, or lunar_normals_derived from NASA's heights at the Moon's real
// relief), `mipmaps` (off: the shimmer the lecture warns of), `uv` and `view=lod` (where the u seam picks a
// wrong mip level and how to avoid it), `prec` (the panel shows its silhouette error).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/constants.hpp>

#include "common/lesson/step.h"
#include "common/assets/assets.h"
#include "common/image/normalmap.h"
#include "common/measure/silhouette.h"
#include "common/scene/lighting.h"
#include "tangent_frames.h"

namespace cglab {

namespace {

// The Moon's relief as a normal map the project derives itself, on first use, into the asset cache, as
//   cglab normalmap --from-height lunar_height -o lunar_normals_derived.png --scale 1.95 --wrap would.
// --scale is the height of full white in texel widths. Assumption: lunar_bumpmap.jpg's grey range, 5..250
// of 255 as measured, spans the Moon's relief of about ±10 km (LOLA: −9.1 km to +10.8 km about the 1737.4 km
// reference sphere). Full white then stands 20 km·255/245 = 20.8 km high; a texel of the 1024×512 map is
// 2π·1737.4 km / 1024 = 10.66 km wide at the equator and as tall, so scale = 20.8 / 10.66 = 1.95. At
// latitude φ a texel is only cos φ as wide, which a flat height map cannot say: u-slopes there come out
// cos φ too shallow (half at 60°). --wrap: the equirectangular map is periodic in u.
constexpr double kReliefKm = 20, kMoonRadiusKm = 1737.4, kGreyMin = 5, kGreyMax = 250, kHeightMapWidth = 1024;
std::string lunarScale() {
  const double texelKm = 2 * glm::pi<double>() * kMoonRadiusKm / kHeightMapWidth;
  char text[16];
  std::snprintf(text, sizeof text, "%.3g", kReliefKm * 255 / (kGreyMax - kGreyMin) / texelKm);
  return text;
}
const bool derivedRegistered = registerGeneratedAsset(
    {"lunar_normals_derived", ".png",
     {{"cglab.normalmap.scale", lunarScale()}, {"cglab.normalmap.method", "central"}, {"cglab.normalmap.wrap", "u"}},
     [](const std::string& path) {
       writeNormalMapFromHeight(resolveInput("source", "lunar_height"), path,
                                {.scale = std::stod(lunarScale()), .wrapU = true});
     }});

// The light sits this far from the moon's centre (the textbook light's |(5,2,2)| is 5.7).
constexpr float kLightDistance = 5;
// Camera space: the moon's centre is cam_distance ahead; the light circles it in the view's horizontal
// plane, so light = −θ is the mirror image of light = θ.
glm::vec3 lightEyePosition(const ParamSet& p) {
  const float angle = glm::radians(float(p.f("light")));
  return glm::vec3(0, 0, -float(p.f("cam_distance"))) + kLightDistance * glm::vec3(std::sin(angle), 0, std::cos(angle));
}

// The smallest prec, in steps of 8, whose silhouette error stays under half a pixel at 720 px tall (the
// window's and the bench's frame) from the default distance 3.2: 0.48 px (56: 0.62, 48: 0.85; cglab bench 10.3).
constexpr int kDefaultPrec = 64;

}  // namespace

class Moon : public Step {
 public:
  StepInfo info() const override { return {"10.3", "moon", "The moon: texture and normal map (月球例子)"}; }

  std::vector<ParamDecl> params() const override {
    std::vector<ParamDecl> p = {
        ParamDecl::choice("mode", "both", {"texture", "normal_map", "both"},
                          "the lecture's pictures: the moon's texture, its normal map on the material, both blended"),
        ParamDecl::real("light", -60, -180, 180, "deg",
                        "light direction about the view's vertical axis: -90 from the left, 0 from the camera, "
                        "+90 from the right")
            .cpuOnly(),
        ParamDecl::file("texture", ParamType::Image, "moon_color", "colour texture, equirectangular"),
        ParamDecl::file("normal_map", ParamType::Image, "moon_normals",
                        "tangent-space normal map: moon_normals (Stellarium) or lunar_normals_derived (NASA heights)"),
        ParamDecl::flag("mipmaps", true, "trilinear mip chains on both maps; off: no chain, minified maps shimmer")
            .cpuOnly(),
        ParamDecl::choice("uv", "vertex", {"vertex", "per_pixel", "tarini"},
                          "u from the vertices (seam duplicated), per pixel from the position (a wrong-mip line "
                          "on the seam), per pixel with Tarini's two-branch fix"),
        ParamDecl::choice("view", "shaded", {"shaded", "lod"},
                          "shaded, or the mip level each map is read at (red: texture, green: normal map)"),
        ParamDecl::integer("prec", kDefaultPrec, 3, 1024, "", "sphere resolution; the panel shows its silhouette error")
            .cpuOnly(),
    };
    for (auto& d : tangentFrameParams()) p.push_back(d);
    for (auto d : adsParams()) {
      if (d.name == "light_pos") continue;  // `light` places it
      // a grey moon; and the blend adds global ambient untextured: 0.7 would lift every pixel to 0.7 grey
      if (d.name == "material")
        d.def[0] = double(std::find(d.choices.begin(), d.choices.end(), "silver") - d.choices.begin());
      if (d.name == "global_ambient") d.def[0] = 0.1;
      p.push_back(d);
    }
    for (auto& d : cameraParams(90, 0, 3.2)) p.push_back(d);  // yaw 90°: the near side, u = 0.5, faces us
    return p;
  }

  std::vector<std::string> aovs() const override {
    return {"normal", "geonormal", "tangent", "bitangent", "position", "eyepos", "uv"};
  }

  void draw(const ParamSet& p, Frame& f) override {
    f.drawn = ViewHeight{f.height};
    const std::string mode = p.choice("mode"), tangents = p.choice("tangents");
    const int prec = p.i("prec");
    const bool texture = mode != "normal_map", normalMap = mode != "texture";
    // the tangents only where a normal map needs them
    const gl::Mesh& mesh = f.gpu.mesh("moon" + std::to_string(prec) + (normalMap ? tangents : "-"), [&] {
      return normalMap ? sphereWithTangents(prec, tangents) : sphere(prec, Position | Normal | UV);
    });
    gl::Program& prog = f.gpu.program({"10_surface_detail/moon.vert", "10_surface_detail/moon.frag"}, p);
    if (!prog.ok()) return;
    f.use(prog, p, glm::mat4(1));
    uploadAds(prog, p, lightEyePosition(p));
    // equirectangular maps: u wraps around the sphere, v clamps at the poles
    const gl::TextureOptions opt{.min = p.b("mipmaps") ? gl::MinFilter::Trilinear : gl::MinFilter::Linear,
                                 .repeatV = false};
    gl::TextureOptions mapOpt = opt;
    mapOpt.normalMap = true;
    if (normalMap) f.gpu.texture(p, "normal_map", mapOpt).bind(0);
    if (texture) f.gpu.texture(p, "texture", opt).bind(1);
    mesh.draw();
  }

  const std::vector<CounterDecl>& counters() const override {
    static const std::vector<CounterDecl> declared = {
        {"fragments", CounterDecl::Events, "fragments shaded"},
        {"bend", CounterDecl::Sum, "Σ angle by which the map bends the normal, °"},
        {"max_bend", CounterDecl::Max, "the largest such angle, °"},
        tangentFallbackCounter()};
    return declared;
  }

  std::vector<Note> notes(const ParamSet& p, const Measured& m) const override {
    const std::string bend = trf("mean %.2f°, max %.1f°", m.mean("bend", "fragments"), m.max("max_bend"));
    const ViewHeight* view = m.drawn<ViewHeight>();
    if (!view) return {{"normal bent by the map", bend}};  // no frame yet: no picture to measure the outline in
    const double px = sphereSilhouetteErrorPx(p.i("prec"), p.f("cam_distance"), view->px, kFovDeg);
    const std::string silhouette =
        px < 0 ? tr("none: the camera is inside the sphere") : trf("%.2f px at %d px tall", px, view->px);
    return {{"silhouette error", silhouette, px >= 0.5}, {"normal bent by the map", bend}};
  }

 private:
  static constexpr double kFovDeg = 45;  // the orbit camera's vertical field of view (camera.h)
  struct ViewHeight {                    // the frame's height: the silhouette's error is in its pixels
    int px;
  };
};

CGLAB_STEP(Moon);

}  // namespace cglab
