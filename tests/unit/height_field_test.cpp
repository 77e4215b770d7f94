// Step 10.5's CPU side without GL: the rectangular plane grid, the terrain grid sizes and mip levels, and
// the grid error estimate against a map built here.
#include <gtest/gtest.h>

#include <cmath>

#include "chapters/10_surface_detail/height_field.h"
#include "common/scene/geometry.h"

using namespace cglab;

namespace {

// A one-level field whose posts hold f(x/(w−1), y/(h−1)), rows from v = 0 up like the texture's.
HeightField field(int w, int h, double (*f)(double, double)) {
  HeightField hf;
  HeightField::Level l{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) l.h.push_back(float(f(double(x) / (w - 1), double(y) / (h - 1))));
  hf.levels.push_back(l);
  hf.minH = 0, hf.maxH = 1;
  return hf;
}

double ramp(double u, double v) { return 0.25 * u + 0.75 * v; }
double parabola(double u, double) { return u * u; }
double bumps(double u, double v) { return 0.5 + 0.5 * std::sin(12 * u) * std::cos(9 * v); }

}  // namespace

TEST(HeightField, RectangularPlaneGridKeepsTheSquareAndItsOrder) {
  const MeshData m = planeGrid(2.0f, 4, 3, Position | UV);
  EXPECT_EQ(m.vertexCount(), 12u);
  EXPECT_EQ(m.triangleCount(), 12u);  // 3 × 2 cells
  EXPECT_EQ(m.uvs.front(), glm::vec2(0, 1));
  EXPECT_EQ(m.uvs.back(), glm::vec2(1, 0));
  EXPECT_EQ(m.positions.back(), glm::vec3(1, 0, 1));
  const MeshData square = planeGrid(2.0f, 5, Position), same = planeGrid(2.0f, 5, 5, Position);
  EXPECT_EQ(square.positions, same.positions);
  EXPECT_EQ(square.indices, same.indices);
}

TEST(HeightField, GridSizeFollowsTheMapsAspectAndItsMipLevel) {
  const HeightField hf = field(403, 344, ramp);
  const GridSize full = gridSize(hf, 403), half = gridSize(hf, 202);
  EXPECT_EQ(full.nu, 403);
  EXPECT_EQ(full.nv, 344);  // one vertex per texel both ways
  EXPECT_EQ(half.nu, 202);
  EXPECT_EQ(half.nv, 173);  // 1 + 201·343/402 = 172.5, rounded
  EXPECT_DOUBLE_EQ(gridLod(hf, full), 0.0);
  EXPECT_NEAR(gridLod(hf, half), 1.0, 0.01);  // two texels between vertices
  EXPECT_EQ(gridSize(hf, 2).nv, 2);
}

// Posts at texel centres: a grid reproduces a linear map exactly at any size; on h = u² a grid through every
// other post misses the posts between by ((u + d)² + (u − d)²)/2 − u² = d², d = 1/64; the error of a curved map
// grows as the grid coarsens; and the coarsest grid within a bound meets it.
TEST(HeightField, GridErrorIsZeroOnALinearMapAndGrowsOnACurvedOne) {
  const HeightField flat = field(65, 65, ramp), curved = field(129, 129, bumps), bowl = field(65, 65, parabola);
  for (int grid : {65, 33, 9, 2}) EXPECT_LT(gridError(flat, gridSize(flat, grid)).max, 1e-6) << grid;
  EXPECT_NEAR(gridError(bowl, gridSize(bowl, 33)).max, 1.0 / 4096, 1e-7);
  double last = -1;
  for (int grid : {129, 65, 33, 17, 9}) {
    const GridError e = gridError(curved, gridSize(curved, grid));
    EXPECT_GT(e.max, last) << grid;
    EXPECT_LE(e.rms, e.max);
    last = e.max;
  }
  EXPECT_LT(gridError(curved, gridSize(curved, 129)).max, 1e-6);
  const ErrorTable t = errorTable(curved);
  EXPECT_EQ(t.grid.front(), 129);
  EXPECT_EQ(t.grid.back(), 2);
  EXPECT_DOUBLE_EQ(t.spacing.front(), 1.0);
  const int g = coarsestGridWithin(t, 0.01);
  EXPECT_LE(gridError(curved, gridSize(curved, g)).max, 0.01);
  EXPECT_EQ(coarsestGridWithin(t, 0), 129);  // nothing coarser is exact: the finest
  EXPECT_EQ(patchGrid(curved, 8), 1 + int(std::ceil(128 * std::sqrt(2.0) / 8)));
}
