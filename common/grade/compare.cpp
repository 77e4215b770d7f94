#include "common/grade/compare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/glm.hpp>

#include "common/i18n/text.h"

namespace cglab::grade {

namespace {

// One pixel judged: the colour's largest channel difference and the normal's angle and length against the
// reference's, each with its verdict.
struct Pixel {
  bool covered = false, silhouette = false, nonFinite = false, nonUnit = false, bent = false;
  double colorDiff = 0, angleDeg = 0, length = 1;
  bool colorFail = false;
  bool normalFail() const { return silhouette || nonFinite || nonUnit || bent; }
};

glm::dvec3 rgb(const Image& img, size_t k) {
  const float* p = &img.pixels[k * size_t(img.channels)];
  return {p[0], p[1], p[2]};
}
bool covers(const Image& normal, size_t k) { return normal.pixels[k * 4 + 3] > 0.5f; }

Pixel judge(const Render& ref, const Render& sub, size_t k, const Thresholds& t) {
  Pixel px;
  const bool inRef = covers(ref.normal, k), inSub = covers(sub.normal, k);
  px.covered = inRef || inSub;
  if (!px.covered) return px;
  const glm::dvec3 d = glm::abs(rgb(ref.color, k) - rgb(sub.color, k));
  px.colorDiff = std::max({d.x, d.y, d.z});
  px.colorFail = px.colorDiff > (t.levels + 0.5) / 255;  // (k+0.5)/255: unambiguous on 8-bit values
  px.silhouette = inRef != inSub;
  if (px.silhouette) return px;
  const glm::dvec3 r = rgb(ref.normal, k), s = rgb(sub.normal, k);
  px.nonFinite = !std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z);
  if (px.nonFinite) return px;
  // atan2(|r×s|, r·s): accurate at small angles, where acos of the dot product loses half its digits
  px.angleDeg = glm::degrees(std::atan2(glm::length(glm::cross(r, s)), glm::dot(r, s)));
  px.length = glm::length(s);
  px.bent = px.angleDeg > t.maxAngleDeg;
  px.nonUnit = std::abs(px.length - glm::length(r)) > t.lengthTol;
  return px;
}

void sameSize(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::runtime_error(tr("grade: reference and submission sizes differ"));
}

// Credit falling linearly from 1 at `full` to 0 at `zero` (either order).
double ramp(double x, double full, double zero) { return std::clamp((zero - x) / (zero - full), 0.0, 1.0); }

}  // namespace

Render loadRender(const std::string& base) { return {readImage(base + ".png"), readImage(base + ".normal.exr")}; }

Comparison compare(const Render& ref, const Render& sub, const Thresholds& t) {
  sameSize(ref.color, sub.color);
  sameSize(ref.normal, sub.normal);
  Comparison c;
  double squares = 0, angles = 0;
  size_t both = 0;
  c.minLength = INFINITY, c.maxLength = 0;
  for (size_t k = 0, n = size_t(ref.color.width) * ref.color.height; k < n; ++k) {
    const Pixel px = judge(ref, sub, k, t);
    if (!px.covered) continue;
    ++c.pixels;
    const glm::dvec3 d = rgb(ref.color, k) - rgb(sub.color, k);
    squares += glm::dot(d, d);
    c.colorFail += px.colorFail;
    c.normalFail += px.normalFail();
    c.silhouette += px.silhouette, c.nonFinite += px.nonFinite, c.nonUnit += px.nonUnit, c.bent += px.bent;
    if (px.silhouette || px.nonFinite) continue;
    ++both;
    angles += px.angleDeg;
    c.maxAngleDeg = std::max(c.maxAngleDeg, px.angleDeg);
    c.minLength = std::min(c.minLength, px.length), c.maxLength = std::max(c.maxLength, px.length);
  }
  if (both) c.meanAngleDeg = angles / double(both);
  else c.minLength = c.maxLength = 1;
  const double mse = c.pixels ? squares / (3.0 * double(c.pixels)) : 0;  // over R, G, B of the covered pixels
  // 8-bit values differ by at least 1/255 where they differ: a PSNR above 100 dB means equal
  c.psnr = mse > 0 ? std::min(kPsnrIdentical, -10 * std::log10(mse)) : kPsnrIdentical;
  return c;
}

double credit(const Comparison& c, const GradeTest& test) {
  const Thresholds& t = test.limits;
  double q = 1;
  if (test.normal) q = std::min(q, ramp(c.normalShare(), t.fullShare, t.zeroShare));
  if (test.color) q = std::min({q, ramp(c.colorShare(), t.fullShare, t.zeroShare), ramp(c.psnr, t.fullPsnr, t.zeroPsnr)});
  return q;
}

void writeDiffImage(const std::string& path, const Render& ref, const Render& sub, const GradeTest& test) {
  constexpr int kScale = 2;  // 128x96 renders are small to look at
  const int w = ref.color.width, h = ref.color.height, rows = test.normal ? 2 : 1;
  const int W = 3 * w * kScale, H = rows * h * kScale;
  std::vector<unsigned char> out(size_t(W) * H * 3, 0);
  auto put = [&](int panel, int row, int x, int y, glm::dvec3 c) {
    c = glm::clamp(c, 0.0, 1.0);
    for (int dy = 0; dy < kScale; ++dy)
      for (int dx = 0; dx < kScale; ++dx) {
        const size_t o = 3 * (size_t((row * h + y) * kScale + dy) * W + size_t((panel * w + x) * kScale + dx));
        for (int i = 0; i < 3; ++i) out[o + i] = (unsigned char)(c[i] * 255 + 0.5);
      }
  };
  const glm::dvec3 magenta(1, 0, 1), cyan(0, 1, 1);
  auto overIt = [](double x) { return glm::dvec3(1, std::clamp(x, 0.0, 1.0), 0); };  // red, to yellow at x = 1
  const Thresholds& t = test.limits;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t k = size_t(y) * w + x;
      const Pixel px = judge(ref, sub, k, t);
      put(0, 0, x, y, rgb(ref.color, k));
      put(1, 0, x, y, rgb(sub.color, k));
      if (px.covered)
        put(2, 0, x, y, px.silhouette ? magenta : px.colorFail ? overIt(px.colorDiff / 0.25)
                                                : glm::dvec3(0.35 * px.colorDiff * 255 / (t.levels + 0.5)));
      if (!test.normal) continue;
      auto shown = [&](const Image& n) {
        const glm::dvec3 v = rgb(n, k);
        return covers(n, k) && std::isfinite(v.x + v.y + v.z) ? v * 0.5 + 0.5 : glm::dvec3(covers(n, k) ? cyan : glm::dvec3(0));
      };
      put(0, 1, x, y, shown(ref.normal));
      put(1, 1, x, y, shown(sub.normal));
      if (px.covered)
        put(2, 1, x, y, px.silhouette ? magenta : px.nonFinite ? cyan : px.bent || px.nonUnit ? overIt(px.angleDeg / 45)
                                                                : glm::dvec3(0.35 * px.angleDeg / t.maxAngleDeg));
    }
  writePng(path, W, H, 3, out);
}

}  // namespace cglab::grade
