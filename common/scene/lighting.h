// The lecture's ADS (Blinn-Phong) light and material: a positional light given in world space and lit in
// camera space, a global ambient, and the textbook's materials.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "common/gl/program.h"
#include "common/params/params.h"

namespace cglab {

std::vector<ParamDecl> adsParams();  // material, light_pos, global_ambient
// Sets globalAmbient, light.{ambient,diffuse,specular,position} (camera space) and
// material.{ambient,diffuse,specular,shininess}, the struct uniforms of shaders/common/ads.glsl.
void uploadAds(gl::Program& prog, const ParamSet& p, const glm::mat4& view);
// The same with the light placed by the step, in camera space: reads material and global_ambient only.
void uploadAds(gl::Program& prog, const ParamSet& p, const glm::vec3& lightEyePos);

}  // namespace cglab
