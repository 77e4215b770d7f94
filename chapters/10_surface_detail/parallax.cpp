// Step 10.6: parallax occlusion mapping (视差遮蔽贴图), the fragment shader's answer to "too few vertices".
// Step 10.5 moved vertices and needed as many as the map has texels; here the plane stays flat and each
// fragment moves its texture lookup to where the view ray meets the height field under the plane: the
// relief hides itself and shifts with the view, with four vertices. It cannot give the plane a silhouette.
// Tweak: `mode` (from Kaneko's one-lookup offset to a layered march refined by interpolation or binary
// search), `height_scale` (0: plain normal mapping, bit for bit; large: the layers show as slices),
// `min_layers`/`max_layers` (accuracy against cost), `self_shadow`, `view=steps` (what the march costs
// where), `surface=terrain` (step 10.5's DEM on a flat plane), a grazing camera (`cam_pitch` near 0).
#include <cstdio>

#include "common/scene/geometry.h"
#include "common/scene/lighting.h"
#include "parallax_plane.h"

namespace cglab {

class Parallax : public Step {
 public:
  StepInfo info() const override { return {"10.6", "parallax", "Parallax occlusion mapping (视差遮蔽贴图)"}; }

  std::vector<ParamDecl> params() const override {
    std::vector<ParamDecl> p = {
        ParamDecl::choice("surface", "wall", {"wall", "terrain"},
                          "the stone wall (colour, normal and height maps) or step 10.5's DEM terrain as a flat plane"),
        ParamDecl::choice("mode", "occlusion", {"none", "parallax", "offset_limited", "steep", "occlusion", "relief"},
                          "none: normal mapping only; parallax: shift by depth·V.xy/V.z (Kaneko 2001); offset_limited: "
                          "without /V.z (Welsh 2004); steep: layered march; occlusion: steep, then the crossing "
                          "between the last two layers (Tatarchuk 2006); relief: steep, then binary search"),
        ParamDecl::real("height_scale", 0.05, -1, 1, "units",
                        "height of white above black; the plane is the relief's top; negative: white lowest")
            .log(),
        ParamDecl::integer("min_layers", 8, 1, 256, "", "march layers seen head-on"),
        // 16: at the 45° view 99.7 % of the pixels within one texel of the exact hit at 4.7 lookups a pixel; 32
        // reaches 99.8 % at 6.0 and costs the default frame 1.5-2 ms more in the window (`cglab bench 10.6`)
        ParamDecl::integer("max_layers", 16, 1, 256, "", "march layers at a grazing view (blended by the view's cosine)"),
        ParamDecl::flag("self_shadow", false, "shadows of the relief: a second march from the hit toward the light")
            .compiledIn(),
        ParamDecl::choice("view", "shaded", {"shaded", "steps", "uv_shift"},
                          "shaded, height lookups per pixel, or the uv shift in texels (red 1, yellow 10, white 100)"),
        ParamDecl::file("color_map", ParamType::Image, "stone_color", "the wall's colour texture"),
        ParamDecl::file("normal_map", ParamType::Image, "stone_normal", "the wall's tangent-space normal map, RGB = (N+1)/2"),
        ParamDecl::file("heightmap", ParamType::Image, "stone_height", "the wall's heights, grey, white highest"),
        ParamDecl::file("terrain_heightmap", ParamType::Image, "terrain_dem",
                        "the terrain's heights, grey (step 10.5's default: USGS DEM, 236-1076 m as 0-1)"),
        ParamDecl::real("tiles", 2, 0.25, 64, "", "the wall's maps repeat this often across it").cpuOnly(),
    };
    for (auto d : adsParams()) {
      if (d.name == "material") d.def[0] = 1;  // silver: the wall's texture gives the colour
      p.push_back(d);
    }
    for (auto& d : cameraParams(30, 20, 3.2)) p.push_back(d);
    return p;
  }

  std::vector<std::string> aovs() const override {
    return {"normal", "geonormal", "tangent", "bitangent", "position", "eyepos", "uv"};
  }

  void draw(const ParamSet& p, Frame& f) override {
    const gl::Texture& heights = f.gpu.texture(p, heightParam(p), heightOptions(p));
    const ParallaxPlane plane = parallaxPlane(p, heights.width, heights.height);
    const gl::Mesh& mesh = f.gpu.mesh("parallax plane", [] { return planeGrid(2.0f, 2, Position | Normal | UV | Tangent); });
    gl::Program& prog = f.gpu.program({"10_surface_detail/parallax.vert", "10_surface_detail/parallax.frag"}, p);
    if (!prog.ok()) return;
    f.use(prog, p, plane.model);
    uploadAds(prog, p, f.camera.view);
    prog.set("stOrigin", glm::vec2(plane.stOrigin));
    prog.set("stSpan", glm::vec2(plane.stSpan));
    prog.set("stPerUnit", glm::vec2(plane.stPerUnit()));
    if (p.choice("surface") == "wall") {
      f.gpu.texture(p, "color_map", {}).bind(0);
      f.gpu.texture(p, "normal_map", {.normalMap = true}).bind(1);
    }
    heights.bind(2);
    mesh.draw();
  }

  const std::vector<CounterDecl>& counters() const override {
    static const std::vector<CounterDecl> declared = {
        {"fragments", CounterDecl::Events, "fragments shaded"},
        {"lookups", CounterDecl::Sum, "height lookups of the march"},
        {"max_lookups", CounterDecl::Max, "most height lookups in one fragment"},
        {"shift", CounterDecl::Sum, "uv shift, texels"},
        {"max_shift", CounterDecl::Max, "largest uv shift, texels"},
    };
    return declared;
  }

  std::vector<Note> notes(const ParamSet& p, const Measured& m) const override {
    const std::string mode = p.choice("mode");
    std::vector<Note> n = {
        {"height lookups", trf("mean %.2f, max %.0f per fragment", m.mean("lookups", "fragments"), m.max("max_lookups"))},
        {"uv shift", trf("mean %.2f, max %.1f texels", m.mean("shift", "fragments"), m.max("max_shift"))}};
    if (mode == "steep" || mode == "occlusion" || mode == "relief")
      n.push_back({"march layers", trf("%d head-on to %d at grazing", p.i("min_layers"), p.i("max_layers"))});
    return n;
  }
};

CGLAB_STEP(Parallax);

}  // namespace cglab
