#include "common/measure/silhouette.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/scene/geometry.h"

namespace cglab {

// A triangle inscribed in the unit sphere lies in a plane √(1 − Rc²) from the centre, Rc its circumradius
// |a|·|b|·|a−b| / (2·|a×b|) for edges a, b from one corner. The plane dips deepest at the circumcentre, which
// for the lattice's near-right triangles lies on the hypotenuse, inside the triangle: the bound is reached.
double sphereFacetGap(int prec) {
  static std::map<int, double> cache;
  if (auto it = cache.find(prec); it != cache.end()) return it->second;
  const MeshData m = sphere(prec, Position);
  double gap = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 p0(m.positions[m.indices[t]]), a = glm::dvec3(m.positions[m.indices[t + 1]]) - p0,
        b = glm::dvec3(m.positions[m.indices[t + 2]]) - p0;
    const double twiceArea = glm::length(glm::cross(a, b));
    if (twiceArea < 1e-12) continue;  // the zero-area triangles at the poles
    const double rc = glm::length(a) * glm::length(b) * glm::length(a - b) / (2 * twiceArea);
    gap = std::max(gap, 1 - std::sqrt(std::max(0.0, 1 - rc * rc)));
  }
  return cache[prec] = gap;
}

// The facets lie between the unit sphere and the sphere of radius 1 − gap. A sphere of radius ρ at distance
// d subtends asin(ρ/d), an outline of radius f·ρ/√(d² − ρ²) pixels with f = heightPx / (2·tan(fov/2)); the
// two outlines' difference bounds how far inside the true one the mesh's can fall.
double sphereSilhouetteErrorPx(int prec, double distance, int heightPx, double fovDeg) {
  if (distance <= 1) return -1;
  const double f = heightPx / (2 * std::tan(fovDeg * M_PI / 360)), inner = 1 - sphereFacetGap(prec);
  return f * (1 / std::sqrt(distance * distance - 1) - inner / std::sqrt(distance * distance - inner * inner));
}

}  // namespace cglab
