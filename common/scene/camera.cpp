#include "common/scene/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace cglab {

std::vector<ParamDecl> cameraParams(double yawDeg, double pitchDeg, double distance) {
  return {ParamDecl::real("cam_yaw", yawDeg, -180, 180, "deg", "camera orbit angle about the y axis").cpuOnly().inGroup("camera"),
          ParamDecl::real("cam_pitch", pitchDeg, -89, 89, "deg", "camera elevation above the xz plane").cpuOnly().inGroup("camera"),
          ParamDecl::real("cam_distance", distance, 0.2, 100, "units", "camera distance from the origin")
              .log()
              .cpuOnly()
              .inGroup("camera")};
}

Camera orbitCamera(const ParamSet& p, float aspect) {
  const double yaw = glm::radians(p.f("cam_yaw")), pitch = glm::radians(p.f("cam_pitch"));
  const double d = p.f("cam_distance");
  Camera c;
  c.eye = glm::vec3(d * std::cos(pitch) * std::sin(yaw), d * std::sin(pitch), d * std::cos(pitch) * std::cos(yaw));
  c.view = glm::lookAt(c.eye, glm::vec3(0), glm::vec3(0, 1, 0));
  c.proj = glm::perspective(glm::radians(45.0f), aspect, 0.1f, 1000.0f);
  return c;
}

void orbitDrag(ParamSet& p, double dx, double dy) {
  double yaw = p.f("cam_yaw") - 0.3 * dx;  // 0.3° per pixel
  yaw = std::remainder(yaw, 360.0);
  const auto& pd = p.decl("cam_pitch");
  const double pitch = std::clamp(p.f("cam_pitch") + 0.3 * dy, pd.min, pd.max);
  p.edit("cam_yaw")[0] = std::clamp(yaw, -180.0, 180.0);
  p.edit("cam_pitch")[0] = pitch;
}

void orbitZoom(ParamSet& p, double wheel) {
  const auto& d = p.decl("cam_distance");
  p.edit("cam_distance")[0] = std::clamp(p.f("cam_distance") * std::pow(0.9, wheel), d.min, d.max);
}

}  // namespace cglab
