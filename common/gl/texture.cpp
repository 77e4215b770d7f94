#include "common/gl/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cglab::gl {

namespace {
// The texel c = (N+1)/2 with N scaled to unit length; a zero N (c = 0.5) becomes the flat (0,0,1).
void unitNormal(float* c) {
  const double x = 2.0 * c[0] - 1, y = 2.0 * c[1] - 1, z = 2.0 * c[2] - 1, len = std::sqrt(x * x + y * y + z * z);
  const double n[3] = {len > 1e-6 ? x / len : 0, len > 1e-6 ? y / len : 0, len > 1e-6 ? z / len : 1};
  for (int k = 0; k < 3; ++k) c[k] = float(0.5 * (n[k] + 1));
}
// A normal-map texel as c = (N+1)/2 in RGB. N is 2c-1 of an integer file's channels, the channels themselves
// in a float file (signed); a two-channel map gives x and y, the unit normal's z = sqrt(1 - x² - y²) (clamped
// at 0: rounding can push x² + y² just past 1 near the horizon).
void normalTexel(const float* src, size_t channels, bool floating, float* dst) {
  double n[3];
  for (size_t k = 0; k < std::min<size_t>(channels, 3); ++k) n[k] = floating ? src[k] : 2.0 * src[k] - 1;
  if (channels == 2) n[2] = std::sqrt(std::max(0.0, 1 - n[0] * n[0] - n[1] * n[1]));
  for (int k = 0; k < 3; ++k) dst[k] = float(0.5 * (n[k] + 1));
}

}  // namespace

Texture::Texture(const Image& img, const TextureOptions& opt) : width(img.width), height(img.height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (img.width > maxSize || img.height > maxSize)
    throw std::invalid_argument("image of " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                                " exceeds GL_MAX_TEXTURE_SIZE " + std::to_string(maxSize) + "; give a smaller image");
  const size_t w = size_t(img.width), h = size_t(img.height), c = size_t(img.channels);
  if (opt.normalMap && c == 1)
    throw std::invalid_argument("a one-channel image is not a normal map (one number a texel is a height); give an "
                                "RGB or RG normal map, or make one: cglab normalmap --from-height H.png -o N.png");
  // RGBA, rows flipped so that image row 0 lands at v = 1; grey images fill RGB, A = 1
  std::vector<float> rgba(w * h * 4);
  for (size_t y = 0; y < h; ++y)
    for (size_t x = 0; x < w; ++x) {
      const float* src = &img.pixels[((h - 1 - y) * w + x) * c];
      float* dst = &rgba[(y * w + x) * 4];
      for (size_t k = 0; k < 3; ++k) dst[k] = src[std::min(k, c >= 3 ? k : 0)];
      dst[3] = c == 4 ? src[3] : 1.0f;
      if (opt.normalMap) normalTexel(src, c, img.floating, dst);
      if (opt.flipGreen) dst[1] = 1.0f - dst[1];
      if (opt.unitNormals) unitNormal(dst);
    }
  const bool mips = opt.min != MinFilter::Linear;
  levels = mips ? 1 + int(std::floor(std::log2(std::max(img.width, img.height)))) : 1;
  // keep the file's precision: 8-bit stays 8-bit, 16-bit 16-bit, half half, float float (a float file's
  // values may be negative or above 1: an unsigned normalized format would clamp them); unit normals need 16 bits
  const int bits = opt.unitNormals ? std::max(img.bits, 16) : img.bits;
  const GLenum format = img.floating ? (bits <= 16 ? GL_RGBA16F : GL_RGBA32F)
                                     : bits <= 8 ? GL_RGBA8 : bits <= 16 ? GL_RGBA16 : GL_RGBA32F;
  const size_t texel = bits <= 8 ? 4 : bits <= 16 ? 8 : 16;
  glCreateTextures(GL_TEXTURE_2D, 1, &id_);
  glTextureStorage2D(id_, levels, format, img.width, img.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(id_, 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT, rgba.data());
  if (mips) glGenerateTextureMipmap(id_);
  for (int l = 0; l < levels; ++l) bytes += size_t(std::max(img.width >> l, 1)) * size_t(std::max(img.height >> l, 1)) * texel;
  const GLenum minFilter = opt.min == MinFilter::Linear ? GL_LINEAR
                           : opt.min == MinFilter::NearestMip ? GL_LINEAR_MIPMAP_NEAREST
                                                               : GL_LINEAR_MIPMAP_LINEAR;
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, opt.repeatU ? GL_REPEAT : GL_CLAMP_TO_EDGE);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, opt.repeatV ? GL_REPEAT : GL_CLAMP_TO_EDGE);
  if (opt.anisotropy > 1 && mips && GLAD_GL_EXT_texture_filter_anisotropic)
    glTextureParameterf(id_, GL_TEXTURE_MAX_ANISOTROPY_EXT, opt.anisotropy);
}

Texture::~Texture() { glDeleteTextures(1, &id_); }

}  // namespace cglab::gl
