// Step 10.2: tangent-space normal mapping (法线贴图, 切线空间).
// The normal comes from a map (RGB = (N+1)/2) whose x and y tilt away from "straight up" in the surface's
// own frame: tangent T, bitangent B, normal N, assembled per fragment into the TBN matrix.
// Tweak: `tangents` (the lecture's pole value, the exact linear one, per-vertex normalized, generated for
// any mesh, a glTF file's stored ones, or none at all from screen derivatives), `space=world` (why tangent
// space: try wall vs floor), `view` (the map, T, B, N, the tangent error: against the sphere's exact frame,
// or a file's stored tangents against generated ones), `normal_map`, `mesh` (an OBJ or glTF file).
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/lesson/step.h"
#include "common/assets/assets.h"
#include "common/i18n/text.h"
#include "common/scene/lighting.h"
#include "common/scene/mesh_file.h"
#include "tangent_frames.h"

namespace cglab {

class NormalMapping : public Step {
 public:
  StepInfo info() const override { return {"10.2", "normal_mapping", "Normal mapping in tangent space (法线贴图)"}; }

  std::vector<ParamDecl> params() const override {
    std::vector<ParamDecl> p = {
        ParamDecl::file("normal_map", ParamType::Image, "stone_normal", "tangent-space normal map, RGB = (N+1)/2"),
        ParamDecl::choice("space", "tangent", {"tangent", "world"}, "the map's normals taken in tangent or world space"),
        ParamDecl::choice("view", "shaded", {"shaded", "normal_map", "tangent", "bitangent", "normal", "tangent_error"},
                          "shaded, the map, T, B, N as colours, or the tangent's error against the exact frame"),
        ParamDecl::choice("object", "sphere", {"sphere", "torus", "floor", "wall"},
                          "the mapped surface: the lecture's sphere, the torus, a floor facing +y, a wall facing +z")
            .cpuOnly(),
        ParamDecl::file("mesh", ParamType::Mesh, "", "an OBJ or glTF file to map instead of `object` (needs uvs); empty: none")
            .orNone(),
        ParamDecl::integer("prec", 48, 3, 1024, "", "sphere and torus resolution (textbook 48)").cpuOnly(),
        ParamDecl::real("tile_u", 4, 0.25, 64, "", "map repeats around u").cpuOnly(),
        ParamDecl::real("tile_v", 2, 0.25, 64, "", "map repeats along v").cpuOnly(),
        ParamDecl::real("frames", 0, 0, 0.5, "units", "each vertex's T (red), B (green), N (blue) drawn this long; 0: none")
            .cpuOnly(),
    };
    for (auto& d : tangentFrameParams()) p.push_back(d);
    for (auto& d : adsParams()) p.push_back(d);
    for (auto& d : cameraParams(0, 20, 2.6)) p.push_back(d);
    return p;
  }

  std::vector<std::string> aovs() const override {
    return {"normal", "geonormal", "tangent", "bitangent", "position", "eyepos", "uv"};
  }

  void draw(const ParamSet& p, Frame& f) override {
    const std::string mode = p.choice("tangents"), object = p.choice("object"), obj = p.str("mesh");
    const int prec = p.i("prec");
    const gl::Mesh& mesh = f.gpu.mesh(obj + object + mode + std::to_string(prec), [&] { return buildMesh(p); });
    gl::Program& prog =
        f.gpu.program({"10_surface_detail/normal_mapping.vert", "10_surface_detail/normal_mapping.frag"}, p);
    if (!prog.ok()) return;
    const bool wall = obj.empty() && object == "wall";
    const glm::mat4 model = wall ? glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(1, 0, 0)) : glm::mat4(1);
    f.use(prog, p, model);
    uploadAds(prog, p, f.camera.view);
    prog.set("v_matrix", f.camera.view);
    prog.set("tiling", glm::vec2(p.f("tile_u"), p.f("tile_v")));
    prog.set("analyticSphere", int(obj.empty() && object == "sphere"));
    prog.set("storedTangents", int(!obj.empty() && mode == "stored"));
    prog.set("capY", float(std::cos(glm::pi<double>() / prec)));  // y of the first ring below a pole
    // a mesh file's own normal map (glTF normalTexture) replaces the default one
    const std::string own = obj.empty() ? "" : fileInfo(obj).normalTexture;
    if (!own.empty() && p.str("normal_map") == p.decl("normal_map").defText) {
      ParamSet withOwn = p;
      withOwn.set("normal_map", own);
      f.gpu.texture(withOwn, "normal_map", {.normalMap = true}).bind(0);
    } else {
      f.gpu.texture(p, "normal_map", {.normalMap = true}).bind(0);
    }
    mesh.draw();
    if (p.f("frames") > 0 && f.aov == 0 && mode != "derivative") drawFrames(p, f, mesh, model);
  }

  const std::vector<CounterDecl>& counters() const override {
    static const std::vector<CounterDecl> declared = {
        {"fragments", CounterDecl::Events, "fragments shaded"},
        {"max_error", CounterDecl::Max, "largest angle between the tangent used and the sphere's exact one, °"},
        {"max_cap_error", CounterDecl::Max, "the same in the polar-cap triangles, °"},
        tangentFallbackCounter()};
    return declared;
  }

  std::vector<Note> notes(const ParamSet& p, const Measured& m) const override {
    const std::string all = trf("%.3g°", m.max("max_error")), cap = trf("%.3g°", m.max("max_cap_error"));
    const std::string fallback = trf("%u of %u fragments", m.events("fallback"), m.events("fragments"));
    if (!p.str("mesh").empty() && p.choice("tangents") == "stored")
      return {{"max stored vs generated tangent, on screen", all, !(m.max("max_error") <= 0.5)},
              fileInfo(p.str("mesh")).stored(), {"zero-length tangent fallback", fallback}};
    if (!p.str("mesh").empty()) return {fileInfo(p.str("mesh")).stored(), {"zero-length tangent fallback", fallback}};
    if (p.choice("object") != "sphere")
      return {{"tangent error", tr("exact frame known for the sphere only")}, {"zero-length tangent fallback", fallback}};
    return {{"max tangent error", all, !(m.max("max_error") <= 1)},
            {"max tangent error, polar caps", cap, !(m.max("max_cap_error") <= 1)},
            {"zero-length tangent fallback", fallback}};
  }

 private:
  // The tangent frames the shading used, as line segments over the surface (a debug view, not in AOVs).
  static void drawFrames(const ParamSet& p, Frame& f, const gl::Mesh& mesh, const glm::mat4& model) {
    gl::Program& lines = f.gpu.program({"10_surface_detail/tangent_frame_lines.vert",
                                        "10_surface_detail/tangent_frame_lines.frag"}, p);
    if (!lines.ok()) return;
    f.use(lines, p, model);
    lines.set("frameLength", float(p.f("frames")));
    lines.set("lectureBitangent", int(p.choice("handedness") == "lecture"));
    mesh.drawPerVertex(GL_LINES, 6);  // per vertex: N, T and B, two ends each
  }

  // What a mesh file brings besides its triangles: its normal map, and its stored tangents against those we
  // generate, over its corners. Read once per file; the note is written in the language shown when asked for.
  struct FileInfo {
    StoredTangentError error;
    size_t storedTangents;  // corners with a stored tangent: 0 where the file stores none
    std::string normalTexture;
    Note stored() const {
      const std::string text = storedTangents == 0
                                   ? tr("the file stores no tangents")
                                   : trf("max %.3g°, w differs at %zu of %zu corners", error.maxDeg, error.wMismatches,
                                         storedTangents);
      return {"stored vs generated tangents", text, !(error.maxDeg <= 0.5) || error.wMismatches > 0};
    }
  };
  const FileInfo& fileInfo(const std::string& mesh) const {
    if (fileInfoOf_.first != mesh) {
      const FileMesh m = loadMeshFile(resolveInput("mesh", mesh), Position | Normal | UV | Tangent);
      fileInfoOf_ = {mesh, {storedTangentError(m), m.storedTangents.size(), m.normalTexture}};
    }
    return fileInfoOf_.second;
  }
  mutable std::pair<std::string, FileInfo> fileInfoOf_;

  // The mesh with the tangents the chosen mode stores (none for `derivative`).
  static MeshData buildMesh(const ParamSet& p) {
    const std::string mode = p.choice("tangents"), object = p.choice("object");
    if (!p.str("mesh").empty()) return meshFileWithTangents(resolveInput("mesh", p.str("mesh")), mode);
    const unsigned all = Position | Normal | UV | Tangent;
    if (object == "sphere") return sphereWithTangents(p.i("prec"), mode);
    return withTangents(object == "torus" ? torus(0.5f, 0.2f, p.i("prec"), all) : planeGrid(2.0f, 2, all), mode);
  }
};

CGLAB_STEP(NormalMapping);

}  // namespace cglab
