// Step 10.1: procedural bump mapping (过程式凹凸贴图).
// The lecture's first answer to "how do we show a bumpy surface": leave the geometry smooth and change
// the normal with a function, N = normalize(N + a·sin(b·P)), in the fragment shader.
// Tweak: `a` (height of the bumps; negative inverts them, above 1/√3 normals start to flip), `b` (their
// width; large b aliases, and float32 loses the phase of sin(b·P) when b·|P| grows), `variant`
// (the lecture's formula or the surface-gradient projection that never flips), `view` (debug colours).
#include <cmath>
#include <cstdio>

#include "common/lesson/step.h"
#include "common/scene/lighting.h"

namespace cglab {

class ProceduralBump : public Step {
 public:
  StepInfo info() const override { return {"10.1", "procedural_bump", "Procedural bump mapping (过程式凹凸贴图)"}; }

  std::vector<ParamDecl> params() const override {
    std::vector<ParamDecl> p = {
        ParamDecl::real("a", 0.25, -2, 2, "", "height of the bumps: amplitude added to each normal component"),
        ParamDecl::real("b", 100, 0, 1e6, "rad/unit", "width of the bumps: spatial frequency, period 2π/b").log(),
        ParamDecl::choice("variant", "lecture", {"lecture", "surface_gradient"},
                          "lecture: N + a·sin(b·P); surface_gradient: perturbation projected on the tangent plane"),
        ParamDecl::choice("view", "shaded", {"shaded", "normal", "geonormal", "flipped"},
                          "what the pixels show: lit surface, N or geometric N as colour, flipped normals in red"),
        ParamDecl::choice("object", "torus", {"torus", "sphere"}, "the bumped object (textbook: the torus)")
            .cpuOnly(),
        ParamDecl::integer("prec", 48, 3, 1024, "", "mesh resolution: segments around each circle (textbook 48)")
            .cpuOnly(),
    };
    for (auto& d : adsParams()) p.push_back(d);
    for (auto& d : cameraParams(0, 35, 2.6)) p.push_back(d);
    return p;
  }

  std::vector<std::string> aovs() const override { return {"normal", "geonormal", "position", "eyepos"}; }

  void draw(const ParamSet& p, Frame& f) override {
    const int prec = p.i("prec");
    const bool isTorus = p.choice("object") == "torus";
    // positions and normals only: the procedural bump needs no uv and no tangent
    const gl::Mesh& mesh = f.gpu.mesh(p.choice("object") + std::to_string(prec), [&] {
      return isTorus ? torus(0.5f, 0.2f, prec, Position | Normal) : sphere(prec, Position | Normal);
    });
    gl::Program& prog =
        f.gpu.program({"10_surface_detail/procedural_bump.vert", "10_surface_detail/procedural_bump.frag"}, p);
    if (!prog.ok()) return;
    f.use(prog, p, glm::mat4(1));
    uploadAds(prog, p, f.camera.view);
    mesh.draw();
  }

  const std::vector<CounterDecl>& counters() const override {
    static const std::vector<CounterDecl> declared = {
        {"fragments", CounterDecl::Events, "fragments shaded"},
        {"flipped", CounterDecl::Events, "perturbed normals facing away from the geometric normal"},
        {"fallback", CounterDecl::Events, "perturbed normals too short to normalize"},
    };
    return declared;
  }

  std::vector<Note> notes(const ParamSet& p, const Measured& m) const override {
    const unsigned fragments = m.events("fragments"), flipped = m.events("flipped");
    const std::string share =
        trf("%.2f %% of %u fragments", fragments ? 100.0 * flipped / fragments : 0.0, fragments);
    const std::string fallback = trf("%u fragments", m.events("fallback"));
    // sin(b·x) in float32: b·x carries a relative error of 2^-24, an absolute phase error of |b·x|·2^-24
    const double maxCoord = p.choice("object") == "torus" ? 0.7 : 1.0;
    const double phaseErr = p.f("b") * maxCoord * std::ldexp(1.0, -24);
    const std::string phase = trf("%.2g rad at |b·P| = %.3g", phaseErr, p.f("b") * maxCoord);
    return {{"normals facing away", share, flipped > 0},
            {"zero-length fallback", fallback, m.events("fallback") > 0},
            {"float32 phase error", phase, phaseErr > 1e-2}};
  }
};

CGLAB_STEP(ProceduralBump);

}  // namespace cglab
