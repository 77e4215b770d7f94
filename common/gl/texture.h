// 2D textures from images. Image row 0 is the top of the picture, v = 1: the loader flips rows so that
// texture coordinates follow the lecture's convention (v up), once, here.
#pragma once

#include "common/gl/gl.h"
#include "common/image/image_io.h"

namespace cglab::gl {

// How a texture is minified; `Linear` allocates no mip chain at all.
enum class MinFilter { Linear, NearestMip, Trilinear };

struct TextureOptions {
  MinFilter min = MinFilter::Trilinear;
  float anisotropy = 1;     // > 1: anisotropic filtering of that degree (needs a mip chain)
  bool flipGreen = false;   // a DirectX-convention normal map, turned to OpenGL's green = +V on load
  bool repeatU = true;      // wrap in u (equirectangular maps, tiling textures); else clamp
  bool repeatV = true;      // wrap in v (tiling textures); an equirectangular map clamps at the poles
  // A normal map whose texels are made unit normals (2c-1 scaled to length 1) and kept at 16 bits a channel,
  // so that the length of a mip level's average measures the spread of the normals it averages and not the
  // file's rounding (Toksvig, step 10.4): at 8 bits a unit normal's length is off by up to 0.7 %.
  bool unitNormals = false;
  // A tangent-space normal map. RGB maps hold c = (N+1)/2; two-channel maps (BC5-style RG) hold x and y only,
  // and z = sqrt(1 - x² - y²) is rebuilt here, on load, so every shader still reads RGB; float maps (half or
  // float EXR) hold N itself, signed, and are turned into c here. One channel is refused: it is a height map.
  bool normalMap = false;
};

class Texture {
 public:
  // Throws std::invalid_argument with the whole message (what is wrong, what to give instead) for an image
  // larger than GL_MAX_TEXTURE_SIZE or a one-channel normal map.
  Texture(const Image& img, const TextureOptions& opt);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  void bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, id_);
  }
  GLuint id() const { return id_; }
  // Mip level `level` read back as RGBA floats, row 0 at v = 0 (through a framebuffer: OpenGL ES reads no
  // texture directly).
  std::vector<float> readLevel(int level) const;
  size_t bytes = 0;   // GPU bytes, the mip chain included
  // A normal map's mean decoded length, the mean of |2c - 1| over its texels as read (before unitNormals): 1
  // for a normal map, far from it for a colour image or a height map taken for one (-1 for other textures)
  double meanNormalLength = -1;
  int width = 0, height = 0, levels = 1;

 private:
  GLuint id_ = 0;
  GLenum format_ = 0;  // the internal format
};

}  // namespace cglab::gl
