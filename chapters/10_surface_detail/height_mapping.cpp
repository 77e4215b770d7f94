// Step 10.5: height mapping (高度贴图, also displacement mapping).
// A height map read in the vertex shader moves each vertex along its normal, p = vertPos + vertNormal·h·s:
// a terrain from a real USGS DEM, the lecture's moon, and the lecture's limit: a mesh with too few vertices
// cannot carry the map's detail. The tessellation variant (GL 4 tessellation shaders) removes that limit.
// Tweak: `height_scale` (small and large relief; negative pushes the surface in, white lowest), `grid` and
// `prec` (too few vertices and the relief melts), `normals` (the lecture's: lighting ignores the relief),
// `variant`, `view` (the error against the full-resolution surface), `heightmap` (any grey image).
#include <array>
#include <cmath>
#include <cstdio>
#include <span>

#include "common/assets/dem.h"
#include "common/scene/lighting.h"
#include "height_field.h"

namespace cglab {

class HeightMapping : public Step {
 public:
  StepInfo info() const override { return {"10.5", "height_mapping", "Height mapping (高度贴图)"}; }

  std::vector<ParamDecl> params() const override {
    std::vector<ParamDecl> p = {
        ParamDecl::choice("object", "terrain", {"terrain", "moon"}, "the displaced surface: a terrain or the lecture's moon"),
        ParamDecl::file("heightmap", ParamType::Image, "terrain_dem",
                        "terrain heights, grey 8 or 16 bit (colour: its luminance); default: USGS DEM, 236-1076 m as 0-1"),
        ParamDecl::file("color_map", ParamType::Image, "", "terrain colour texture; empty: tinted by height").orNone(),
        ParamDecl::file("moon_heightmap", ParamType::Image, "lunar_height", "the moon's heights, equirectangular"),
        ParamDecl::file("moon_color", ParamType::Image, "moon_color", "the moon's colour texture"),
        ParamDecl::real("height_scale", 0.2, -1000, 1000, "units",
                        "displacement of white along the normal (the lecture's /5.0); negative pushes in, white lowest")
            .log(),
        ParamDecl::choice("normals", "from_height", {"lecture", "from_height"},
                          "lecture: the undisplaced normal (lighting ignores the relief); from_height: the map's slope"),
        ParamDecl::choice("variant", "vertex", {"vertex", "tessellation"},
                          "displace the mesh's vertices (the lecture) or tessellated ones (GL 4 tessellation shaders)")
            .cpuOnly()
            .needing("tessellation", "tessellation"),
        ParamDecl::integer("grid", 0, 0, 2048, "vertices", "terrain vertices along the map's longer side; 0: from map and view")
            .cpuOnly(),
        ParamDecl::integer("prec", 48, 3, 1024, "", "moon sphere resolution (textbook 48)").cpuOnly(),
        // 8 px: the derived grid of the default view, 86 × 74 in the window, draws at 60 fps on llvmpipe; within
        // 1 px it is the full 403 × 344 (276k triangles of ~2 px, 63 ms a frame): `cglab bench 10.5` has both
        ParamDecl::real("pixel_error", 8, 0.1, 64, "px", "screen height error the derived grid and tessellation allow").log(),
        // measured on llvmpipe (Mesa 22.3), `cglab render` of the terrain at 640x360 with every level fixed: 162
        // patches take 1.5 s at level 16, 14 s at 32, 390 s at 64; 3042 patches 0.6 s at level 8, 722 patches at 16
        // lose whole rows of patches
        ParamDecl::integer("max_tess_level", 8, 1, 64, "",
                           "most segments per patch edge (llvmpipe: slow above 8, drops patches from 16)"),
        ParamDecl::choice("view", "shaded", {"shaded", "height_error", "normal_error"},
                          "lit, or the error against the full-resolution surface: red 1 % of the relief / 1°, yellow 10"),
    };
    for (auto d : adsParams()) {
      if (d.name == "material") d.def[0] = 1;  // silver: the texture gives the colour
      p.push_back(d);
    }
    for (auto& d : cameraParams(20, 35, 3.2)) p.push_back(d);
    return p;
  }

  std::vector<std::string> aovs() const override { return {"normal", "geonormal", "position", "eyepos", "uv", "height"}; }

  void draw(const ParamSet& p, Frame& f) override {
    const bool moon = p.choice("object") == "moon", tess = p.choice("variant") == "tessellation";
    const std::string map = moon ? "moon_heightmap" : "heightmap", colour = moon ? "moon_color" : "color_map";
    // vertex-shader lookups: a mip chain for coarse meshes, no anisotropy (docs/architecture.md); the moon wraps u
    const gl::TextureOptions opt{gl::MinFilter::Trilinear, 1, false, moon, false};
    const gl::Texture& heights = f.gpu.texture(p, map, opt);
    const HeightField& hf = map_.field(heights, map, p.str(map), moon);
    const double s = p.f("height_scale"), focal = f.camera.proj[1][1] * f.height / 2;  // px per unit at distance 1
    const Shown shown = {hf.colour, tess, focal / nearestDistance(f.camera.eye, hf, s, moon), std::abs(s) * (hf.maxH - hf.minH)};
    const MeshPlan m = moon ? moonMesh(p.i("prec"), hf) : map_.terrainMesh(p, hf, f.camera.eye, focal, tess);
    f.drawn = Drawn{shown, m, map_.label()};
    char key[64];
    std::snprintf(key, sizeof key, "%s %d × %d%s", m.sphere ? "moon" : "terrain", m.nu, m.nv, tess ? " patches" : "");
    const gl::Mesh& mesh = f.gpu.mesh(key, [&] {
      const unsigned attrs = tess ? UV : Position | Normal | UV;  // patches carry only uv
      MeshData d = moon ? sphere(m.nu, attrs) : planeGrid(2.0f, m.nu, m.nv, attrs);
      d.closed = false;  // displaced, the surface can fold over and show the back of its triangles
      return d;
    });
    gl::Program& prog = f.gpu.program(tess ? kPatchStages : kVertexStages, p);
    if (!prog.ok()) return;
    f.use(prog, p, glm::mat4(1));
    uploadAds(prog, p, f.camera.view);
    prog.set("postFirst", moon ? glm::vec2(0) : glm::vec2(hf.postCoord({0, 0})));  // uv 0 and 1: the first and
    prog.set("postLast", moon ? glm::vec2(1) : glm::vec2(hf.postCoord({1, 1})));    // last texel centres
    prog.set("wrapU", int(moon));
    prog.set("colourHeight", int(hf.colour));
    prog.set("lod", float(m.lod));
    prog.set("heightRange", glm::vec2(hf.minH, hf.maxH));
    prog.set("invRelief", measurable(shown.relief) ? float(1 / shown.relief) : 0.0f);
    const bool textured = !p.str(colour).empty();
    prog.set("useColorMap", int(textured));
    if (textured) f.gpu.texture(p, colour, opt).bind(0);
    heights.bind(1);
    if (!tess) return mesh.draw();
    const ErrorTable& t = map_.table();
    std::array<float, 48> spacing{}, error{};  // TABLE_SIZE in tess_error.glsl
    const size_t entries = std::min(t.spacing.size(), spacing.size());
    for (size_t k = 0; k < entries; ++k) spacing[k] = float(t.spacing[k]), error[k] = float(t.maxError[k]);
    prog.set("tableSpacing", std::span<const float>(spacing.data(), entries));
    prog.set("tableError", std::span<const float>(error.data(), entries));
    prog.set("tableEntries", int(entries));
    prog.set("focalPx", float(focal));
    prog.set("viewport", glm::vec2(f.width, f.height));
    prog.set("mapTexels", moon ? glm::vec2(hf.width(), hf.height()) : glm::vec2(hf.width() - 1, hf.height() - 1));
    mesh.drawPatches();
  }

  const std::vector<CounterDecl>& counters() const override {
    static const std::vector<CounterDecl> declared = heightCounters();
    return declared;
  }

  std::vector<Note> notes(const ParamSet& p, const Measured& c) const override {
    const Drawn* d = c.drawn<Drawn>();
    if (!d) return {};  // no frame yet: no mesh chosen, no map read
    const MeshPlan& mesh = d->mesh;
    const Shown& shown = d->shown;
    const std::string meshLabel = mesh.label();
    std::vector<Note> n = {
        {"mesh", shown.tess ? trf("%s patches, up to level %d, mip level by distance", meshLabel.c_str(), p.i("max_tess_level"))
                            : trf("%s vertices, mip level %.2f", meshLabel.c_str(), mesh.lod)},
        {"height map", d->map->text()}};
    const MeasuredError m = measuredError(c);
    if (shown.tess && c.taken() && !c.counted("tes_runs"))  // counted per pixel: the fragment stage only
      n.push_back({"tessellated vertices", tr("not counted: this GL counts per pixel, in the fragment stage only")});
    else if (shown.tess)
      n.push_back({"tessellated vertices", trf("%u evaluation-shader runs", m.tesRuns)});
    if (mesh.predictedPx >= 0)
      n.push_back({"grid height error (CPU, at the posts)",
                   trf("%.2f px on the screen, largest over the posts", mesh.predictedPx),
                   mesh.predictedPx > p.f("pixel_error")});
    if (c.taken() && !measurable(shown.relief)) {
      n.push_back({"height error vs full resolution",
                   trf("not measured: the relief %.3g units is below float resolution (%.0e)", shown.relief,
                       kMinMeasuredRelief)});
    } else if (c.taken()) {
      const double px = m.maxHeight * shown.relief * shown.pxPerUnit;  // as if at the nearest point: a bound
      n.push_back({"height error vs full resolution",
                   trf("RMS %.3g %%, max %.3g %% of the relief (≤ %.2g px)", 100 * m.rmsHeight, 100 * m.maxHeight, px),
                   px > p.f("pixel_error")});
      n.push_back({"normal error vs full resolution", trf("RMS %.2f°, max %.1f°", m.rmsNormalDeg, m.maxNormalDeg),
                   p.choice("normals") == "lecture"});
    }
    if (shown.colour)
      n.push_back({"colour height map", tr("height = Rec.709 luminance 0.2126 R + 0.7152 G + 0.0722 B"), true});
    return n;
  }

 private:
  // Below this relief (units) the displacement is within a few float ulps of a unit position: an error in
  // units of the relief would be rounding noise divided by ~0, and 1/relief overflows float (at
  // height_scale = 1e-40, 0 · inf = NaN). The error is then not measured (invRelief = 0), and the panel says so.
  static constexpr double kMinMeasuredRelief = 1e-5;
  static bool measurable(double relief) { return relief >= kMinMeasuredRelief; }

  struct Shown {  // the map and the view as the frame saw them
    bool colour = false, tess = false;
    double pxPerUnit = 0, relief = 0;  // px per unit at the nearest point; |s|·(max h − min h)
  };
  struct Drawn {  // Frame::drawn: what the notes tell of a frame
    Shown shown;
    MeshPlan mesh;
    std::shared_ptr<const HeightMapCache::Label> map;
  };
  static inline const std::vector<std::string> kVertexStages = {"10_surface_detail/height_mapping.vert",
                                                                 "10_surface_detail/height_mapping.frag"};
  static inline const std::vector<std::string> kPatchStages = {
      "10_surface_detail/height_mapping_patch.vert", "10_surface_detail/height_mapping.tesc",
      "10_surface_detail/height_mapping.tese", "10_surface_detail/height_mapping.frag"};

  HeightMapCache map_;
};

CGLAB_STEP(HeightMapping);

}  // namespace cglab
