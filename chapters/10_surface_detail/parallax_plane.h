// What step 10.6 knows of its plane on the CPU: where the plane lies and how its texture coordinates cover it
// (the step's uniforms), and the exact intersection of a view ray with the height field under it, against
// which the bench and the tests measure each mode's shifted texture coordinates.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/lesson/render.h"
#include "height_field.h"

namespace cglab {

// planeGrid(2)'s object space (facing +y, x = 2u − 1, z = 1 − 2v), placed as the relief's top: for
// height_scale s the surface lies at s·h, so its top is max(s, 0) (white for s > 0, black for s < 0), and
// the height field lies at most |s| below the plane.
struct ParallaxPlane {
  glm::mat4 model{1};               // object to world: the wall faces +z, the terrain +y
  glm::dvec2 stOrigin{0}, stSpan{1};  // st = stOrigin + uv·stSpan: the wall's tiles, the terrain's texel centres
  double top = 0;
  glm::dvec2 stPerUnit() const { return stSpan / 2.0; }  // the plane is 2 units a side
};
ParallaxPlane parallaxPlane(const ParamSet& p, int mapWidth, int mapHeight);

// The height map parameter the surface reads, and how it is sampled: the wall tiles, the terrain clamps.
const std::string& heightParam(const ParamSet& p);
gl::TextureOptions heightOptions(const ParamSet& p);

// The first point where the ray from `eye` through the plane point `p` (both object space, p on the plane)
// meets the surface s·h under it, h bilinear in level 0 as GL filters it (f's wrapU and wrapV), in double.
struct ExactHit {
  glm::dvec2 st{0};
  bool overPlane = true;  // false: the ray leaves the relief through the plane's side (a silhouette)
  bool defined = true;    // false: the eye is not above the plane
};
ExactHit exactHit(const HeightField& f, const ParallaxPlane& plane, double s, glm::dvec3 eye, glm::dvec3 p);

// A render's shifted st (the `uv` AOV) against exactHit at each covered pixel, in texels of the height map.
struct UvError {
  std::vector<double> texels;  // one per pixel where the reference is defined
  size_t outside = 0;          // of those, the pixels whose exact hit is not over the plane
  double shareBelow(double limit) const;
  double quantile(double q) const;  // NaN wins
};
// Renders `step` (10.6) with `p` through `r` at w × h: the uv and position AOVs, the height map read back.
UvError measureUvError(Renderer& r, Step& step, const ParamSet& p, int w, int h);

}  // namespace cglab
