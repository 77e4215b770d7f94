// Tangent-space normal maps on the CPU, in double precision: from a height map, to and from the bytes of
// an RGB image, and how much direction each encoding loses.
//
// Tangent space here: x grows with u (to the right in the image), y grows with v (up: row 0 of an image is
// v = 1, so image rows run against y), z points out of the surface. A normal field is stored like the
// image it came from or goes to: width·height entries, top row first.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/image/image_io.h"

namespace cglab {

// How the slope of the height field is estimated at a texel.
enum class SlopeMethod {
  Central,  // (z[i+1] − z[i−1]) / 2: second order, centred on the texel
  Sobel,    // central differences smoothed by [1 2 1]/4 across the slope direction (Sobel / 8)
  Forward,  // z[i+1] − z[i]: first order at the texel, really the slope half a texel further on
};

// Which way green points. The framework works in OpenGL convention (docs/architecture.md); DirectX maps store −y.
enum class NormalConvention { OpenGL, DirectX };

// The normals of the surface z = scale·h over the texel grid.
//
// h is the height image's value in [0,1] (8- and 16-bit images are scaled so; float images are taken as
// stored). A grey image gives h directly (grey + alpha: the grey channel); a colour image gives its Rec.709
// luminance 0.2126 R + 0.7152 G + 0.0722 B of the stored values, since a height map is data, not light.
//
// `scale` is the height of a full-white texel in units of the texel spacing: neighbouring texels are one
// unit apart in x and y, a texel of value h stands scale·h units high, and the normal is
//   N = normalize(−∂z/∂x, −∂z/∂y, 1),   x to the right (u), y up (v).
// A ramp that rises by 1 across w texels (h = i/(w−1)) at scale s therefore has the slope s/(w−1). Negative
// scale inverts the relief (white is low, as in a depth map); 0 gives the flat normal (0,0,1).
//
// Borders: with wrapU the field is periodic in u (column w−1 neighbours column 0: equirectangular planet
// maps, u-tiling textures). Otherwise, and always in v, the differences turn one-sided at the border rather
// than clamping to the edge: clamping would halve the slope there and frame every map with a line of
// too-flat normals. Central and Sobel use the second-order one-sided (−3z₀ + 4z₁ − z₂)/2, and Sobel leaves
// the border lines unsmoothed, so the whole map stays second order; Forward repeats the last difference at
// the last texel.
std::vector<glm::vec3> heightToNormals(const Image& height, double scale, SlopeMethod method, bool wrapU = false);

// The lecture's encoding, channel = (N + 1)/2 quantized to `bits` (8 or 16) by rounding to nearest, RGB,
// top row first. 8 bits: one byte a channel; 16 bits: one native-endian uint16 a channel (the layout of
// OpenImageIO's UINT16 and GL_UNSIGNED_SHORT buffers). DirectX convention stores −y in green.
//
// Note that 0 is not representable: (0+1)/2·255 = 127.5 rounds to 128, which decodes to +1/255, so the
// flat normal (0,0,1) comes back as (128,128,255), tilted by 0.32° (docs/architecture.md).
std::vector<unsigned char> encodeNormalMap(const std::vector<glm::vec3>& normals, int width, int height, int bits,
                                           NormalConvention convention);

// How a normal map is made from a height map: what `cglab normalmap` takes as options.
struct NormalMapRecipe {
  double scale = 1;
  SlopeMethod method = SlopeMethod::Central;
  int bits = 8;
  NormalConvention convention = NormalConvention::OpenGL;
  bool wrapU = false;
};
// Reads the height map `heightPath` (InputError, naming the pixel, for NaN or infinity), makes its normal map
// and writes it to `outPath` atomically, the recipe in its PNG metadata (cglab.normalmap.*).
// Returns the map's size.
glm::ivec2 writeNormalMapFromHeight(const std::string& heightPath, const std::string& outPath, const NormalMapRecipe& r);

// The lecture's decoding: N = normalize(2c − 1) with c the channel in [0,1] (readImage's values), green
// negated for DirectX maps. Normalizing here equals the shader's normalize(TBN · n): TBN is a rotation.
std::vector<glm::vec3> decodeNormalMap(const Image& map, NormalConvention convention);

// How far the directions move when a normal field goes through an encoding and back.
struct EncodingError {
  double meanDeg = 0, maxDeg = 0;  // angle between the float normal and its decoded encoding, over texels
  size_t bytesPerTexel = 0;
  std::string name;
};

// The angle errors of RGB8, RGB16 and RG8 (x and y at 8 bits, z = sqrt(max(0, 1 − x² − y²)) rebuilt in the
// shader) for unit normals with z ≥ 0, in that order.
std::vector<EncodingError> measureEncodingErrors(const std::vector<glm::vec3>& normals);

}  // namespace cglab
