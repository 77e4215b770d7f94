#include "common/scene/lighting.h"

namespace cglab {

namespace {
struct Material {
  glm::vec4 ambient, diffuse, specular;
  float shininess;
};
// The textbook's Utils materials (Gordon & Clevenger), shininess as Blinn-Phong exponent before its ×3.
const Material kMaterials[] = {
    {{0.2473f, 0.1995f, 0.0745f, 1}, {0.7516f, 0.6065f, 0.2265f, 1}, {0.6283f, 0.5558f, 0.3661f, 1}, 51.2f},  // gold
    {{0.1923f, 0.1923f, 0.1923f, 1}, {0.5075f, 0.5075f, 0.5075f, 1}, {0.5083f, 0.5083f, 0.5083f, 1}, 51.2f},  // silver
    {{0.2125f, 0.1275f, 0.0540f, 1}, {0.7140f, 0.4284f, 0.1814f, 1}, {0.3936f, 0.2719f, 0.1667f, 1}, 25.6f},  // bronze
};
}  // namespace

std::vector<ParamDecl> adsParams() {
  return {
      ParamDecl::choice("material", "gold", {"gold", "silver", "bronze"}, "the textbook's ADS material").cpuOnly().inGroup("light"),
      ParamDecl::vec3("light_pos", {5, 2, 2}, -50, 50, "units", "positional light, world space (textbook: 5,2,2)")
          .cpuOnly()
          .inGroup("light"),
      ParamDecl::real("global_ambient", 0.7, 0, 1, "", "global ambient intensity (textbook: 0.7)").cpuOnly().inGroup("light"),
  };
}

void uploadAds(gl::Program& prog, const ParamSet& p, const glm::mat4& view) {
  const auto lp = p.v3("light_pos");
  uploadAds(prog, p, glm::vec3(view * glm::vec4(lp[0], lp[1], lp[2], 1)));
}

void uploadAds(gl::Program& prog, const ParamSet& p, const glm::vec3& lightEyePos) {
  const Material& m = kMaterials[p.i("material")];
  const float g = float(p.f("global_ambient"));
  prog.set("globalAmbient", glm::vec4(g, g, g, 1));
  prog.set("light.ambient", glm::vec4(0, 0, 0, 1));
  prog.set("light.diffuse", glm::vec4(1));
  prog.set("light.specular", glm::vec4(1));
  prog.set("light.position", lightEyePos);
  prog.set("material.ambient", m.ambient);
  prog.set("material.diffuse", m.diffuse);
  prog.set("material.specular", m.specular);
  prog.set("material.shininess", m.shininess);
}

}  // namespace cglab
