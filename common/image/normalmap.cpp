#include "common/image/normalmap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "common/i18n/text.h"
#include "common/params/params.h"
#include "common/measure/statistics.h"
#include "common/params/numbers.h"

namespace cglab {

namespace {

// h of every texel, image row order.
std::vector<double> heightValues(const Image& img) {
  if (img.width < 1 || img.height < 1 || img.channels < 1) throw InputError(tr("the height map is empty; give a grey image"));
  const size_t texels = size_t(img.width) * img.height;
  std::vector<double> h(texels);
  for (size_t t = 0; t < texels; ++t) {
    const float* c = &img.pixels[t * img.channels];
    h[t] = img.channels >= 3 ? 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2] : c[0];
  }
  return h;
}

// One line of the grid (a row in +x, or a column in +y, which runs from the bottom row up): n samples,
// `stride` apart in memory. `wrapped` reads index k modulo n, for periodic lines.
struct Line {
  const double* first;
  std::ptrdiff_t stride;
  int n;
  bool periodic;
  double operator[](int k) const { return first[k * stride]; }
  double wrapped(int k) const { return (*this)[((k % n) + n) % n]; }
};

Line row(const std::vector<double>& f, int w, int r, bool periodic) { return {&f[size_t(r) * w], 1, w, periodic}; }
Line columnUp(const std::vector<double>& f, int w, int h, int i) {
  return {&f[size_t(h - 1) * w + i], -std::ptrdiff_t(w), h, false};
}

// df/dk at sample k, in units of f per sample.
double centralSlope(const Line& f, int k) {
  if (f.n == 1) return 0;
  if (f.periodic) return (f.wrapped(k + 1) - f.wrapped(k - 1)) / 2;
  if (f.n == 2) return f[1] - f[0];
  // One-sided second order at the ends: the derivative at 0 of the parabola through f0, f1, f2.
  if (k == 0) return (-3 * f[0] + 4 * f[1] - f[2]) / 2;
  if (k == f.n - 1) return (3 * f[k] - 4 * f[k - 1] + f[k - 2]) / 2;
  return (f[k + 1] - f[k - 1]) / 2;
}

// f(k+1) − f(k) = f'(k + ½) + f'''/24 + ...: the slope half a sample further on, taken as the slope at k.
double forwardSlope(const Line& f, int k) {
  if (f.n == 1) return 0;
  if (f.periodic) return f.wrapped(k + 1) - f.wrapped(k);
  if (k == f.n - 1) return f[k] - f[k - 1];
  return f[k + 1] - f[k];
}

// (f(k−1) + 2 f(k) + f(k+1)) / 4 = f(k) + f''(k)/4 + ...: the Sobel operator's smoothing, weights summing
// to 1 so that a constant slope passes unchanged. Its error is second order; at a bounded end the outside
// sample is extrapolated linearly, 2 f(0) − f(1), which leaves f(0) as it is and keeps that order (clamping
// to the edge, (3 f(0) + f(1))/4, would be first order there).
double smoothed(const Line& f, int k) {
  if (!f.periodic && (k == 0 || k == f.n - 1)) return f[k];
  return (f.wrapped(k - 1) + 2 * f[k] + f.wrapped(k + 1)) / 4;
}

// RGB channel code of one normal component, rounding (n+1)/2 · max to nearest.
unsigned quantize(double n, unsigned max) {
  return unsigned(std::lround(std::clamp((n + 1) / 2, 0.0, 1.0) * max));
}
double dequantize(unsigned code, unsigned max) { return 2.0 * code / max - 1; }

// atan2(|a×b|, a·b) keeps its precision at the tiny angles of 16-bit encodings, where acos(a·b) loses it.
double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}


Image readHeight(const std::string& path) {
  Image img;
  try {
    img = readImage(path);
  } catch (const InputError& e) {
    throw InputError(trf("--from-height: %s", e.what()));
  }
  for (size_t k = 0; k < img.pixels.size(); ++k)
    if (!std::isfinite(img.pixels[k])) {
      const size_t texel = k / img.channels;
      throw InputError(trf("--from-height '%s' holds NaN or infinity at pixel (%zu, %zu); give finite heights",
                           path.c_str(), texel % size_t(img.width), texel / size_t(img.width)));
    }
  return img;
}

}  // namespace

std::vector<glm::vec3> heightToNormals(const Image& height, double scale, SlopeMethod method, bool wrapU) {
  if (!std::isfinite(scale)) throw std::invalid_argument("heightToNormals: scale must be finite");
  const int w = height.width, h = height.height;
  const std::vector<double> heights = heightValues(height);
  const size_t texels = heights.size();

  // dh/dx and dh/dy per texel spacing, image row order; y = h−1−r counts rows from the bottom.
  std::vector<double> dx(texels), dy(texels);
  const auto slope = method == SlopeMethod::Forward ? forwardSlope : centralSlope;
  for (int r = 0; r < h; ++r)
    for (int i = 0; i < w; ++i) {
      dx[size_t(r) * w + i] = slope(row(heights, w, r, wrapU), i);
      dy[size_t(r) * w + i] = slope(columnUp(heights, w, h, i), h - 1 - r);
    }
  if (method == SlopeMethod::Sobel) {
    // Sobel x = [1 2 1]ᵀ/4 (across, in y) ⊗ [−1 0 1]/2 (along x): smooth each slope across its direction.
    std::vector<double> sx(texels), sy(texels);
    for (int r = 0; r < h; ++r)
      for (int i = 0; i < w; ++i) {
        sx[size_t(r) * w + i] = smoothed(columnUp(dx, w, h, i), h - 1 - r);
        sy[size_t(r) * w + i] = smoothed(row(dy, w, r, wrapU), i);
      }
    dx.swap(sx), dy.swap(sy);
  }

  std::vector<glm::vec3> normals(texels);
  for (size_t t = 0; t < texels; ++t)
    normals[t] = glm::vec3(glm::normalize(glm::dvec3(-scale * dx[t], -scale * dy[t], 1)));
  return normals;
}

std::vector<unsigned char> encodeNormalMap(const std::vector<glm::vec3>& normals, int width, int height, int bits,
                                           NormalConvention convention) {
  if (bits != 8 && bits != 16) throw std::invalid_argument("encodeNormalMap: bits must be 8 or 16");
  if (width < 1 || height < 1 || normals.size() != size_t(width) * height)
    throw std::invalid_argument("encodeNormalMap: normals.size() must be width·height");
  const unsigned max = (1u << bits) - 1;
  const double green = convention == NormalConvention::DirectX ? -1 : 1;
  std::vector<unsigned char> bytes(normals.size() * 3 * (bits / 8));
  for (size_t t = 0; t < normals.size(); ++t) {
    const glm::dvec3 n = normals[t];
    const unsigned code[3] = {quantize(n.x, max), quantize(green * n.y, max), quantize(n.z, max)};
    for (int c = 0; c < 3; ++c) {
      if (bits == 8) {
        bytes[3 * t + c] = static_cast<unsigned char>(code[c]);
      } else {
        const auto v = static_cast<std::uint16_t>(code[c]);
        std::memcpy(&bytes[2 * (3 * t + c)], &v, sizeof v);
      }
    }
  }
  return bytes;
}

std::vector<glm::vec3> decodeNormalMap(const Image& map, NormalConvention convention) {
  if (map.channels < 3)
    throw InputError(trf("the normal map has %d channel(s); give an RGB image", map.channels));
  const double green = convention == NormalConvention::DirectX ? -1 : 1;
  std::vector<glm::vec3> normals(size_t(map.width) * map.height);
  for (size_t t = 0; t < normals.size(); ++t) {
    const float* c = &map.pixels[t * map.channels];
    normals[t] = glm::vec3(glm::normalize(glm::dvec3(2.0 * c[0] - 1, green * (2.0 * c[1] - 1), 2.0 * c[2] - 1)));
  }
  return normals;
}

std::vector<EncodingError> measureEncodingErrors(const std::vector<glm::vec3>& normals) {
  const auto rgb = [](unsigned max) {
    return [max](const glm::dvec3& n) {
      return glm::dvec3(dequantize(quantize(n.x, max), max), dequantize(quantize(n.y, max), max),
                        dequantize(quantize(n.z, max), max));
    };
  };
  // Near the horizon z = sqrt(1 − x² − y²) is steep: a rounding of x or y by 1/255 moves z by x/(255 z).
  const auto rg8 = [](const glm::dvec3& n) {
    const double x = dequantize(quantize(n.x, 255), 255), y = dequantize(quantize(n.y, 255), 255);
    return glm::dvec3(x, y, std::sqrt(std::max(0.0, 1 - x * x - y * y)));
  };
  const auto measure = [&](auto roundTrip, size_t bytes, std::string name) {
    EncodingError e{0, 0, bytes, std::move(name)};
    for (const glm::vec3& f : normals) {
      const glm::dvec3 n = glm::normalize(glm::dvec3(f));
      const double a = angleDeg(n, glm::normalize(roundTrip(n)));
      e.meanDeg += a;
      e.maxDeg = nanMax(e.maxDeg, a);
    }
    if (!normals.empty()) e.meanDeg /= double(normals.size());
    return e;
  };
  return {measure(rgb(255), 3, "RGB8"), measure(rgb(65535), 6, "RGB16"), measure(rg8, 2, "RG8, z rebuilt")};
}

glm::ivec2 writeNormalMapFromHeight(const std::string& heightPath, const std::string& outPath, const NormalMapRecipe& r) {
  const Image height = readHeight(heightPath);
  const std::vector<unsigned char> bytes =
      encodeNormalMap(heightToNormals(height, r.scale, r.method, r.wrapU), height.width, height.height, r.bits, r.convention);
  const char* methods[] = {"central", "sobel", "forward"};
  const Metadata meta{{"cglab.normalmap.source", heightPath},
                      {"cglab.normalmap.scale", shortestText(r.scale)},
                      {"cglab.normalmap.method", methods[int(r.method)]},
                      {"cglab.normalmap.convention", r.convention == NormalConvention::OpenGL ? "gl" : "dx"},
                      {"cglab.normalmap.bits", std::to_string(r.bits)},
                      {"cglab.normalmap.wrap", r.wrapU ? "u" : "none"},
                      {"cglab.version", CGLAB_VERSION},
                      {"Software", std::string("CG Lab ") + CGLAB_VERSION}};
  if (r.bits == 8) {
    writePng(outPath, height.width, height.height, 3, bytes, meta);
  } else {
    std::vector<std::uint16_t> channels(bytes.size() / 2);
    std::memcpy(channels.data(), bytes.data(), bytes.size());
    writePng16(outPath, height.width, height.height, 3, channels, meta);
  }
  return {height.width, height.height};
}

}  // namespace cglab
