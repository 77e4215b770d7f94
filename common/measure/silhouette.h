// How far the lecture sphere's flat facets fall from the true sphere, as the outline on screen shows it:
// the measure behind a sphere step's `prec` (step 10.3's panel, its bench and its tests).
#pragma once

namespace cglab {

// How deep the facets of sphere(prec) dip below the unit sphere, as a fraction of the radius, measured on
// the mesh (cached per prec).
double sphereFacetGap(int prec);

// How far the mesh's outline can fall inside the true outline, in pixels, for the unit sphere seen from
// `distance` in a frame `heightPx` tall with a vertical field of view of `fovDeg`; -1 from inside the sphere.
double sphereSilhouetteErrorPx(int prec, double distance, int heightPx, double fovDeg);

}  // namespace cglab
