#include "common/gl/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/gl/tier.h"
#include "common/i18n/text.h"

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
    throw std::invalid_argument(trf("image of %dx%d exceeds GL_MAX_TEXTURE_SIZE %d; give a smaller image", img.width,
                                    img.height, int(maxSize)));
  const size_t w = size_t(img.width), h = size_t(img.height), c = size_t(img.channels);
  if (opt.normalMap && c == 1)
    throw std::invalid_argument(tr("a one-channel image is not a normal map (one number a texel is a height); give an "
                                   "RGB or RG normal map, or make one: cglab normalmap --from-height H.png -o N.png"));
  // RGBA, rows flipped so that image row 0 lands at v = 1; grey images fill RGB, A = 1
  std::vector<float> rgba(w * h * 4);
  double lengths = 0;
  for (size_t y = 0; y < h; ++y)
    for (size_t x = 0; x < w; ++x) {
      const float* src = &img.pixels[((h - 1 - y) * w + x) * c];
      float* dst = &rgba[(y * w + x) * 4];
      for (size_t k = 0; k < 3; ++k) dst[k] = src[std::min(k, c >= 3 ? k : 0)];
      dst[3] = c == 4 ? src[3] : 1.0f;
      if (opt.normalMap) normalTexel(src, c, img.floating, dst);
      if (opt.flipGreen) dst[1] = 1.0f - dst[1];
      if (opt.normalMap) lengths += std::hypot(2.0 * dst[0] - 1, 2.0 * dst[1] - 1, 2.0 * dst[2] - 1);
      if (opt.unitNormals) unitNormal(dst);
    }
  if (opt.normalMap) meanNormalLength = lengths / double(w * h);
  const bool mips = opt.min != MinFilter::Linear;
  levels = mips ? 1 + int(std::floor(std::log2(std::max(img.width, img.height)))) : 1;
  // keep the file's precision: 8-bit stays 8-bit, 16-bit 16-bit, half half, float float (a float file's
  // values may be negative or above 1: an unsigned normalized format would clamp them); unit normals need 16 bits
  const int bits = opt.unitNormals ? std::max(img.bits, 16) : img.bits;
  GLenum format = img.floating ? (bits <= 16 ? GL_RGBA16F : GL_RGBA32F)
                               : bits <= 8 ? GL_RGBA8 : bits <= 16 ? GL_RGBA16 : GL_RGBA32F;
  // OpenGL ES 3.0 has no 16-bit unsigned normalized format and filters 32-bit floats only with
  // OES_texture_float_linear: 32-bit floats where it has that (a 16-bit step of 1.5e-5 kept exactly), else half
  // floats (steps of 2.4e-4 to 4.9e-4 between 0.5 and 1, said by capabilities)
  if (capabilities().es && format == GL_RGBA16) format = capabilities().floatTextureFiltering ? GL_RGBA32F : GL_RGBA16F;
  if (capabilities().es && format == GL_RGBA32F && !capabilities().floatTextureFiltering) format = GL_RGBA16F;
  format_ = format;
  const size_t texel = bits <= 8 ? 4 : bits <= 16 ? 8 : 16;
  GLint bound = 0;  // made while a frame draws: the texture its active unit holds stays bound
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // the texels in the type of the format (OpenGL ES converts nothing): unsigned normalized as GL rounds
  // floats to them, round(clamp(c, 0, 1)·(2^bits − 1))
  auto unorm = [&](auto one) {
    std::vector<decltype(one)> v(rgba.size());
    for (size_t k = 0; k < v.size(); ++k) v[k] = decltype(one)(std::lround(std::clamp(rgba[k], 0.0f, 1.0f) * float(one)));
    return v;
  };
  if (format == GL_RGBA8)
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, unorm(uint8_t(255)).data());
  else if (format == GL_RGBA16)
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_SHORT, unorm(uint16_t(65535)).data());
  else
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), img.width, img.height, 0, GL_RGBA, GL_FLOAT, rgba.data());
  if (mips) glGenerateMipmap(GL_TEXTURE_2D);
  for (int l = 0; l < levels; ++l) bytes += size_t(std::max(img.width >> l, 1)) * size_t(std::max(img.height >> l, 1)) * texel;
  const GLenum minFilter = opt.min == MinFilter::Linear ? GL_LINEAR
                           : opt.min == MinFilter::NearestMip ? GL_LINEAR_MIPMAP_NEAREST
                                                               : GL_LINEAR_MIPMAP_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, opt.repeatU ? GL_REPEAT : GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, opt.repeatV ? GL_REPEAT : GL_CLAMP_TO_EDGE);
  if (opt.anisotropy > 1 && mips && GLAD_GL_EXT_texture_filter_anisotropic)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, opt.anisotropy);
  glBindTexture(GL_TEXTURE_2D, GLuint(bound));
}

Texture::~Texture() { glDeleteTextures(1, &id_); }

std::vector<float> Texture::readLevel(int level) const {
  // OpenGL ES reads an 8-bit colour buffer as bytes only: read so, then scaled
  const int w = std::max(width >> level, 1), h = std::max(height >> level, 1);
  GLint read = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, id_, level);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  std::vector<float> rgba(size_t(w) * size_t(h) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (format_ == GL_RGBA8) {
    std::vector<unsigned char> bytes(rgba.size());
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    for (size_t k = 0; k < bytes.size(); ++k) rgba[k] = float(bytes[k]) / 255.0f;
  } else {
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
  glDeleteFramebuffers(1, &fbo);
  return rgba;
}

}  // namespace cglab::gl
