// The orbit camera. Its state is three parameters of the step (cam_yaw, cam_pitch, cam_distance), so a
// headless render is fixed by its parameters, the mouse in a window moves the same values, and PNG
// metadata re-creates the view.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "common/params/params.h"

namespace cglab {

// The camera's parameter declarations, with a step's chosen default view.
std::vector<ParamDecl> cameraParams(double yawDeg, double pitchDeg, double distance);

struct Camera {
  glm::mat4 view{1}, proj{1};
  glm::vec3 eye{0};
};

// Orbit about the origin: yaw about +y, pitch above the xz plane; 45° vertical field of view as in the
// textbook (near 0.1, far 1000).
Camera orbitCamera(const ParamSet& p, float aspect);

// Mouse orbit: drag by (dx, dy) pixels, scroll by `wheel` notches.
void orbitDrag(ParamSet& p, double dx, double dy);
void orbitZoom(ParamSet& p, double wheel);

}  // namespace cglab
