#include "parallax_plane.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "common/measure/statistics.h"

namespace cglab {

ParallaxPlane parallaxPlane(const ParamSet& p, int mapWidth, int mapHeight) {
  ParallaxPlane plane;
  plane.top = std::max(p.f("height_scale"), 0.0);
  if (p.choice("surface") == "wall") {
    const double tiles = p.f("tiles");
    plane.model = glm::translate(glm::mat4(1), glm::vec3(0, 0, float(plane.top))) *
                  glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(1, 0, 0));
    plane.stSpan = glm::dvec2(tiles);
  } else {  // uv 0 and 1 on the first and last texel centres, as step 10.5's terrain
    const glm::dvec2 size(mapWidth, mapHeight);
    plane.model = glm::translate(glm::mat4(1), glm::vec3(0, float(plane.top), 0));
    plane.stOrigin = 0.5 / size;
    plane.stSpan = (size - 1.0) / size;
  }
  return plane;
}

const std::string& heightParam(const ParamSet& p) {
  static const std::string wall = "heightmap", terrain = "terrain_heightmap";
  return p.choice("surface") == "wall" ? wall : terrain;
}

gl::TextureOptions heightOptions(const ParamSet& p) {
  const bool wall = p.choice("surface") == "wall";
  return {.repeatU = wall, .repeatV = wall};
}

// The ray r(τ) = p + τ·d meets the surface where g(τ) = r_y − (s·h − top) drops to 0; g(0) >= 0 and, at the
// depth |s| below the top, g <= 0. Steps of 1/32 texel along the ray find the first sign change, 60 halvings
// then close in on it to double precision. Along the ray the bilinear h is quadratic within each texel cell,
// so a crossing missed between two steps would have to enter and leave the surface within 1/32 texel: a
// sliver of surface thinner than the steps, whose error is then below 1/32 texel.
ExactHit exactHit(const HeightField& f, const ParallaxPlane& plane, double s, glm::dvec3 eye, glm::dvec3 p) {
  const glm::dvec3 d = glm::normalize(p - eye);
  auto stAt = [&](glm::dvec3 q) { return plane.stOrigin + glm::dvec2((q.x + 1) / 2, (1 - q.z) / 2) * plane.stSpan; };
  ExactHit hit;
  hit.st = stAt(p);
  if (!(d.y < 0)) {  // the eye on or below the plane: no ray enters the relief
    hit.defined = false;
    return hit;
  }
  const double relief = std::abs(s), tauMax = relief / -d.y;
  auto g = [&](double tau) {
    const glm::dvec3 q = p + tau * d;
    return q.y - (s * f.sample(stAt(q), 0) - plane.top);
  };
  const glm::dvec2 texels = (stAt(p + tauMax * d) - hit.st) * glm::dvec2(f.width(), f.height());
  const double n = std::min(std::ceil(glm::length(texels) * 32) + 16, double(1 << 22));
  double lo = 0, hi = 0;
  if (relief > 0 && g(0) > 0) {
    for (double i = 1; i <= n; ++i) {
      hi = tauMax * i / n;
      if (g(hi) <= 0) break;
      lo = hi;
    }
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (g(mid) > 0 ? lo : hi) = mid;
    }
  }
  hit.st = stAt(p + 0.5 * (lo + hi) * d);
  const glm::dvec2 a = plane.stOrigin, b = plane.stOrigin + plane.stSpan;
  hit.overPlane = hit.st.x >= a.x && hit.st.x <= b.x && hit.st.y >= a.y && hit.st.y <= b.y;
  return hit;
}

double UvError::shareBelow(double limit) const {
  const auto below = std::count_if(texels.begin(), texels.end(), [&](double e) { return e < limit; });
  return texels.empty() ? 0 : double(below) / double(texels.size());
}

double UvError::quantile(double q) const {
  for (double e : texels)
    if (std::isnan(e)) return e;
  return texels.empty() ? std::numeric_limits<double>::quiet_NaN() : cglab::quantile(texels, q);
}

UvError measureUvError(Renderer& r, Step& step, const ParamSet& p, int w, int h) {
  gl::Framebuffer fb(w, h, gl::ColorFormat::Float);
  const std::vector<float> uv = r.renderAov(step, p, fb, "uv"), position = r.renderAov(step, p, fb, "position");
  const gl::Texture& map = r.resources().texture(p, heightParam(p), heightOptions(p));
  HeightField f = readHeightField(map, false);
  f.wrapU = f.wrapV = p.choice("surface") == "wall";
  const ParallaxPlane plane = parallaxPlane(p, map.width, map.height);
  const glm::dvec3 eye(glm::inverse(glm::dmat4(plane.model)) * glm::dvec4(glm::dvec3(orbitCamera(p, float(w) / float(h)).eye), 1.0));
  const glm::dvec2 size(f.width(), f.height());
  UvError e;
  for (size_t k = 0; k < size_t(w) * h; ++k) {
    if (position[4 * k + 3] < 0.5f) continue;
    const glm::dvec3 at(position[4 * k], position[4 * k + 1], position[4 * k + 2]);
    const ExactHit hit = exactHit(f, plane, p.f("height_scale"), eye, at);
    if (!hit.defined) continue;
    e.texels.push_back(glm::length((glm::dvec2(uv[4 * k], uv[4 * k + 1]) - hit.st) * size));
    e.outside += !hit.overPlane;
  }
  return e;
}

}  // namespace cglab
