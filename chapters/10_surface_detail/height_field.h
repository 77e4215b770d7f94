// What step 10.5 knows of its height map on the CPU, and how it reads what its shaders measured.
//
// A terrain map's texels are posts, point samples of the ground: the shaders map uv 0 to the first texel
// centre and uv 1 to the last, so that a grid of one vertex per texel puts every vertex on a post. A grid
// coarser than the map samples the mip level whose texels lie as far apart as its vertices (docs/architecture.md),
// as textureLod does on the GPU: the levels here are the texture's own, read back, so that the CPU's
// error estimates see the heights the GPU draws.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/lesson/step.h"
#include "common/gl/texture.h"

namespace cglab {

struct HeightField {
  struct Level {
    int width = 0, height = 0;
    std::vector<float> h;  // rows from v = 0 up, the texture's order
  };
  std::vector<Level> levels;
  bool colour = false;          // its channels differ: the height is the Rec.709 luminance
  bool wrapU = false;           // u repeats (an equirectangular planet map); else clamped like a terrain
  bool wrapV = false;           // v repeats too (a tiling texture: step 10.6's wall)
  double minH = 0, maxH = 0;    // over level 0, in map units [0, 1]
  int width() const { return levels[0].width; }
  int height() const { return levels[0].height; }
  double post(int x, int y) const { return levels[0].h[size_t(y) * width() + x]; }
  // textureLod(h, st, lod) with GL_LINEAR_MIPMAP_LINEAR: bilinear in the two levels around lod, blended.
  double sample(glm::dvec2 st, double lod) const;
  // st of a terrain's uv: uv 0 at the first texel centre, 1 at the last.
  glm::dvec2 postCoord(glm::dvec2 uv) const;
};

// Reads every mip level of a height texture back (GL). Grey where R = G = B everywhere, else luminance.
HeightField readHeightField(const gl::Texture& texture, bool wrapU);

// A terrain grid of `grid` vertices along the map's longer side and the other side in proportion, so that
// grid = max(width, height) is one vertex per texel.
struct GridSize {
  int nu = 2, nv = 2;
};
GridSize gridSize(const HeightField& f, int grid);
// The mip level of a grid: log2 of the texels between neighbouring vertices, 0 at one vertex per texel.
double gridLod(const HeightField& f, GridSize n);

// A grid's height error against the full-resolution surface at the posts (one in `stride` each way), in
// map units: the grid's triangles, as planeGrid splits its cells, through its vertices' sampled heights.
struct GridError {
  double max = 0, rms = 0;
};
GridError gridError(const HeightField& f, GridSize n, int stride = 1);

// The tessellation's patch grid: the coarsest whose cell diagonals span at most maxLevel texels.
int patchGrid(const HeightField& f, int maxLevel);

// Grids from one vertex per texel down to 2, four steps per octave: the vertex spacing in texels and the
// height error each makes (map units, posts subsampled to at most 512² per grid). Spacing ascends.
struct ErrorTable {
  std::vector<int> grid;
  std::vector<double> spacing, maxError;
  int stride = 1;  // the posts subsampled, one in stride each way
};
ErrorTable errorTable(const HeightField& f);
// The coarsest grid of the table whose error stays within `allowed` (map units); the finest if none does.
int coarsestGridWithin(const ErrorTable& t, double allowed);

// A terrain grid's height error on the screen, in pixels, seen from `eye` (object space): the largest over
// the posts of |mesh − post|·|s|, the vertical offset's part across the view ray (√(1 − ray_y²/|ray|²)),
// at focalPx / distance pixels per unit. Once a post exceeds `limit` it stops and returns that post's error.
double gridScreenError(const HeightField& f, GridSize n, int stride, glm::dvec3 eye, double s, double focalPx,
                       double limit);
// The coarsest grid of the table whose screen error stays within pixelError; the finest if none does.
int coarsestGridOnScreen(const HeightField& f, const ErrorTable& t, glm::dvec3 eye, double s, double focalPx,
                         double pixelError);

// The mesh a frame of step 10.5 draws: sphere prec nu, or an nu × nv terrain grid (numbers only: a frame
// records it for its notes without allocating).
struct MeshPlan {
  bool sphere = false, derived = false;  // derived: the grid found from pixel_error (grid = 0)
  int nu = 2, nv = 2;
  double lod = 0;
  double predictedPx = -1;  // the grid's largest height error at the posts, px on the screen; -1: not estimated
  std::string label() const;  // "sphere prec 48", "64 × 55 derived", in the panel's language
};
// The lecture's sphere: prec segments around and pole to pole, sampled at the level of their texel spacing.
MeshPlan moonMesh(int prec, const HeightField& hf);

// The map a step draws with: its levels read back from its texture once per map (an InputError for a map
// under 2x2 texels), its error table, its label for the panel, and the grid found for the latest view.
class HeightMapCache {
 public:
  const HeightField& field(const gl::Texture& t, const std::string& param, const std::string& value, bool moon);
  const ErrorTable& table();
  // What the panel says of the map: its size and, for a converted DEM, the heights 0 and 1 stand for (min,
  // max, unit; empty otherwise), kept until the map changes
  struct Label {
    std::array<int, 2> size{};
    std::array<std::string, 3> range;
    std::string text() const;  // "403×344 texels, 236–1076 m as 0–1", in the panel's language
  };
  const std::shared_ptr<const Label>& label() const { return label_; }
  // The terrain grid of `p` (grid, height_scale, pixel_error, max_tess_level) seen from `eye` at `focalPx` px
  // per unit at distance 1: `grid`, or derived: for the vertex variant the coarsest grid whose height error
  // stays within pixel_error pixels on the screen at every post, each seen from where it lies (derived from
  // the nearest point alone, the default view took the full 403 × 344 grid at 140 ms a frame on llvmpipe);
  // for tessellation the coarsest patch grid whose patches need at most max_tess_level segments a side.
  // Found again only when the view, the scale or the grid changes.
  MeshPlan terrainMesh(const ParamSet& p, const HeightField& hf, glm::dvec3 eye, double focalPx, bool tess);

 private:
  struct ViewGrid {
    int grid = 0;
    double px = 0;  // its height error on the screen
  };
  std::string value_, viewKey_;  // the map's parameter value; the view its grid was found for
  bool moon_ = false;
  std::shared_ptr<const Label> label_;
  HeightField field_;
  std::unique_ptr<ErrorTable> table_;
  ViewGrid view_;
};

// From `eye` to the nearest point that the surface displaced by s·h can reach: the terrain's box (x, z in
// [−1, 1]) or the moon's sphere, at least 1e-6.
double nearestDistance(glm::dvec3 eye, const HeightField& f, double s, bool moon);

// The counters of shaders/10_surface_detail/height_mapping.frag and .tese, and what they measure.
std::vector<CounterDecl> heightCounters();
struct MeasuredError {
  unsigned fragments = 0, tesRuns = 0;
  double rmsHeight = 0, maxHeight = 0;  // fractions of the relief |s|·(max h − min h)
  double rmsNormalDeg = 0, maxNormalDeg = 0;
};
MeasuredError measuredError(const Measured& m);

}  // namespace cglab
