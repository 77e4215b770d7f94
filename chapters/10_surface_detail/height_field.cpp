#include "height_field.h"

#include "common/assets/dem.h"
#include "common/measure/statistics.h"
#include "common/i18n/text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cglab {

namespace {

// GL_LINEAR on one level: texel centres at (i + 0.5)/width, clamped to the edge or repeating in u, in v.
double bilinear(const HeightField::Level& l, glm::dvec2 st, bool wrapU, bool wrapV) {
  const double x = st.x * l.width - 0.5, y = st.y * l.height - 0.5;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int xi, int yi) {
    xi = wrapU ? ((xi % l.width) + l.width) % l.width : std::clamp(xi, 0, l.width - 1);
    yi = wrapV ? ((yi % l.height) + l.height) % l.height : std::clamp(yi, 0, l.height - 1);
    return double(l.h[size_t(yi) * l.width + xi]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

}  // namespace

double HeightField::sample(glm::dvec2 st, double lod) const {
  lod = std::clamp(lod, 0.0, double(levels.size() - 1));
  const size_t l0 = size_t(lod);
  const double t = lod - double(l0);
  const double a = bilinear(levels[l0], st, wrapU, wrapV);
  return t > 0 ? (1 - t) * a + t * bilinear(levels[l0 + 1], st, wrapU, wrapV) : a;
}

glm::dvec2 HeightField::postCoord(glm::dvec2 uv) const {
  const glm::dvec2 size(width(), height());
  return (0.5 + uv * (size - 1.0)) / size;
}

HeightField readHeightField(const gl::Texture& texture, bool wrapU) {
  HeightField f;
  f.wrapU = wrapU;
  std::vector<std::vector<float>> rgba(size_t(texture.levels));
  for (int l = 0; l < texture.levels; ++l) {
    rgba[size_t(l)] = texture.readLevel(l);
    f.levels.push_back({std::max(texture.width >> l, 1), std::max(texture.height >> l, 1), {}});
  }
  const std::vector<float>& base = rgba[0];
  for (size_t k = 0; k < base.size() && !f.colour; k += 4) f.colour = base[k] != base[k + 1] || base[k + 1] != base[k + 2];
  for (size_t l = 0; l < rgba.size(); ++l) {
    auto& h = f.levels[l].h;
    h.resize(rgba[l].size() / 4);
    for (size_t k = 0; k < h.size(); ++k) {
      const float* c = &rgba[l][4 * k];  // the shader's dot(texel.rgb, REC709) for a colour map
      h[k] = f.colour ? 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2] : c[0];
    }
  }
  const auto [lo, hi] = std::minmax_element(f.levels[0].h.begin(), f.levels[0].h.end());
  f.minH = *lo, f.maxH = *hi;
  return f;
}

GridSize gridSize(const HeightField& f, int grid) {
  const int longer = std::max(f.width(), f.height());
  auto along = [&](int texels) { return std::max(2, int(std::lround(1 + double(grid - 1) * (texels - 1) / (longer - 1)))); };
  return {along(f.width()), along(f.height())};
}

double gridLod(const HeightField& f, GridSize n) {
  const double spacing = std::max(double(f.width() - 1) / (n.nu - 1), double(f.height() - 1) / (n.nv - 1));
  return std::max(0.0, std::log2(spacing));
}

namespace {
// Calls visit(x, y, |mesh − post|) for every post (one in `stride` each way) until it returns false: the
// height error of a grid at the post, in map units, the grid's triangles as planeGrid splits its cells,
// through its vertices' heights sampled at the grid's mip level.
template <class Visit>
void visitPostErrors(const HeightField& f, GridSize n, int stride, Visit visit) {
  // the vertex heights, rows from v = 1 down as planeGrid lays them
  const double lod = gridLod(f, n);
  std::vector<double> vertex(size_t(n.nu) * n.nv);
  for (int i = 0; i < n.nv; ++i)
    for (int j = 0; j < n.nu; ++j)
      vertex[size_t(i) * n.nu + j] = f.sample(f.postCoord({double(j) / (n.nu - 1), 1.0 - double(i) / (n.nv - 1)}), lod);
  for (int y = 0; y < f.height(); y += stride)
    for (int x = 0; x < f.width(); x += stride) {
      // the post's place in its cell: column j, row i (from the top), fractions fx, fy
      const double gx = double(x) / (f.width() - 1) * (n.nu - 1), gy = (1 - double(y) / (f.height() - 1)) * (n.nv - 1);
      const int j = std::min(int(gx), n.nu - 2), i = std::min(int(gy), n.nv - 2);
      const double fx = gx - j, fy = gy - i;
      const double* a = &vertex[size_t(i) * n.nu + j];  // a, a[1] in this row; a[nu], a[nu+1] in the next
      // planeGrid's cell: triangles (a, c, b) and (b, c, d) split along the diagonal b–c, fx + fy = 1
      const double mesh = fx + fy <= 1 ? a[0] + fx * (a[1] - a[0]) + fy * (a[n.nu] - a[0])
                                       : a[n.nu + 1] + (1 - fx) * (a[n.nu] - a[n.nu + 1]) + (1 - fy) * (a[1] - a[n.nu + 1]);
      if (!visit(x, y, std::abs(mesh - f.post(x, y)))) return;
    }
}
}  // namespace

GridError gridError(const HeightField& f, GridSize n, int stride) {
  GridError e;
  size_t count = 0;
  visitPostErrors(f, n, stride, [&](int, int, double d) {
    e.max = nanMax(e.max, d);  // a NaN height is an error the table must show
    e.rms += d * d;
    ++count;
    return true;
  });
  e.rms = std::sqrt(e.rms / double(count));
  return e;
}

double gridScreenError(const HeightField& f, GridSize n, int stride, glm::dvec3 eye, double s, double focalPx,
                       double limit) {
  double worst = 0;
  visitPostErrors(f, n, stride, [&](int x, int y, double d) {
    const glm::dvec2 uv(double(x) / (f.width() - 1), double(y) / (f.height() - 1));
    const glm::dvec3 ray = glm::dvec3(2 * uv.x - 1, s * f.post(x, y), 1 - 2 * uv.y) - eye;  // planeGrid(2)
    const double distance = std::max(glm::length(ray), 1e-6), across = std::sqrt(std::max(0.0, 1 - ray.y * ray.y / (distance * distance)));
    worst = nanMax(worst, d * std::abs(s) * across * focalPx / distance);
    return worst <= limit;
  });
  return worst;
}

int coarsestGridOnScreen(const HeightField& f, const ErrorTable& t, glm::dvec3 eye, double s, double focalPx,
                         double pixelError) {
  for (size_t k = t.grid.size(); k-- > 0;)
    if (gridScreenError(f, gridSize(f, t.grid[k]), t.stride, eye, s, focalPx, pixelError) <= pixelError) return t.grid[k];
  return t.grid.front();
}

ErrorTable errorTable(const HeightField& f) {
  const int full = std::max(f.width(), f.height());
  const int stride = std::max(1, int(std::ceil(std::sqrt(double(f.width()) * f.height() / (512.0 * 512.0)))));
  ErrorTable t;
  t.stride = stride;
  for (int k = 0, last = 0;; ++k) {
    const int grid = std::max(2, int(std::lround(1 + (full - 1) * std::exp2(-k / 4.0))));
    if (grid == last) continue;
    const GridSize n = gridSize(f, grid);
    t.grid.push_back(grid);
    t.spacing.push_back(std::max(double(f.width() - 1) / (n.nu - 1), double(f.height() - 1) / (n.nv - 1)));
    t.maxError.push_back(gridError(f, n, stride).max);
    if (grid == 2) break;
    last = grid;
  }
  return t;
}

int coarsestGridWithin(const ErrorTable& t, double allowed) {
  for (size_t k = t.grid.size(); k-- > 0;)
    if (t.maxError[k] <= allowed) return t.grid[k];
  return t.grid.front();
}

int patchGrid(const HeightField& f, int maxLevel) {
  for (int g = 2;; ++g) {
    const GridSize n = gridSize(f, g);
    if (std::hypot(double(f.width() - 1) / (n.nu - 1), double(f.height() - 1) / (n.nv - 1)) <= maxLevel) return g;
  }
}

double nearestDistance(glm::dvec3 eye, const HeightField& f, double s, bool moon) {
  const double lo = std::min({0.0, s * f.minH, s * f.maxH}), hi = std::max({0.0, s * f.minH, s * f.maxH});
  const double d = moon ? glm::length(eye) - (1 + hi)
                        : glm::length(eye - glm::clamp(eye, glm::dvec3(-1, lo, -1), glm::dvec3(1, hi, 1)));
  return std::max(d, 1e-6);
}

const HeightField& HeightMapCache::field(const gl::Texture& t, const std::string& param, const std::string& value,
                                         bool moon) {
  if (label_ && value_ == value && moon_ == moon) return field_;
  HeightField f = readHeightField(t, moon);
  if (f.width() < 2 || f.height() < 2)
    throw InputError(trf("%s=%s: a %dx%d map has no relief between texels; give an image of at least 2x2 texels",
                         param.c_str(), value.c_str(), f.width(), f.height()));
  value_ = value, moon_ = moon, field_ = std::move(f), table_.reset(), viewKey_.clear();
  const Metadata meta = readMetadata(resolveImage(param, value));
  Label label{{t.width, t.height}, {}};
  if (meta.count("cglab.height.min"))  // a converted DEM
    label.range = {meta.at("cglab.height.min"), meta.at("cglab.height.max"), meta.at("cglab.height.unit")};
  label_ = std::make_shared<const Label>(std::move(label));
  return field_;
}

std::string HeightMapCache::Label::text() const {
  std::string s = trf("%d×%d texels", size[0], size[1]);
  if (!range[0].empty()) s += trf(", %s–%s %s as 0–1", range[0].c_str(), range[1].c_str(), range[2].c_str());
  return s;
}

const ErrorTable& HeightMapCache::table() {
  if (!table_) table_ = std::make_unique<ErrorTable>(errorTable(field_));
  return *table_;
}

MeshPlan moonMesh(int prec, const HeightField& hf) {
  const double lod = std::max(0.0, std::log2(double(std::max(hf.width(), hf.height())) / prec));
  return {true, false, prec, prec, lod};
}

MeshPlan HeightMapCache::terrainMesh(const ParamSet& p, const HeightField& hf, glm::dvec3 eye, double focalPx, bool tess) {
  int grid = p.i("grid");
  if (grid == 1)
    throw InputError(tr("grid=1: a grid needs 2 vertices a side at least; give 2 or more, or 0 to derive it"));
  const bool derived = grid == 0;
  if (derived && tess) grid = patchGrid(hf, p.i("max_tess_level"));
  const double s = p.f("height_scale"), pixelError = p.f("pixel_error");
  double px = -1;
  if (!tess) {
    char key[160];
    std::snprintf(key, sizeof key, "%.9g %.9g %.9g %.9g %.9g %.9g %d", eye.x, eye.y, eye.z, s, focalPx, pixelError, grid);
    if (viewKey_ != key) {
      const int g = derived ? coarsestGridOnScreen(hf, table(), eye, s, focalPx, pixelError) : grid;
      view_ = {g, gridScreenError(hf, gridSize(hf, g), table().stride, eye, s, focalPx, 1e300)};
      viewKey_ = key;
    }
    grid = view_.grid, px = view_.px;
  }
  const GridSize n = gridSize(hf, grid);
  return {false, derived, n.nu, n.nv, gridLod(hf, n), px};
}

std::string MeshPlan::label() const {
  if (sphere) return trf("sphere prec %d", nu);
  return std::to_string(nu) + " × " + std::to_string(nv) + (derived ? tr(" derived") : "");
}

std::vector<CounterDecl> heightCounters() {
  return {{"fragments", CounterDecl::Events, "fragments that passed the depth test (early fragment tests)"},
          {"max_height_error", CounterDecl::Max, "largest |height − s·h_full| / relief"},
          {"height_error2", CounterDecl::Sum, "Σ (that)²"},
          {"normal_error2", CounterDecl::Sum, "Σ (angle to the full-resolution normal in radians)²"},
          {"tes_runs", CounterDecl::Events, "tessellation evaluation shader runs: the vertices tessellation made",
           false},
          {"max_normal_error", CounterDecl::Max, "largest angle to the full-resolution normal, °"}};
}

MeasuredError measuredError(const Measured& c) {
  MeasuredError m;
  m.fragments = c.events("fragments"), m.tesRuns = c.events("tes_runs");
  m.maxHeight = c.max("max_height_error");
  m.maxNormalDeg = c.max("max_normal_error");
  m.rmsHeight = std::sqrt(c.mean("height_error2", "fragments"));
  m.rmsNormalDeg = glm::degrees(std::sqrt(c.mean("normal_error2", "fragments")));
  return m;
}

}  // namespace cglab
