// The browser build's image codec (common/image/image_io.h): Debian's stb_image decodes (PNG at 8 and 16 bits,
// JPEG, BMP, TGA), PNG's text chunks are read here, and PNGs are written here with zlib. OpenImageIO, the native
// programs' codec, does not build for the browser (docs/web.md).
#include <stb/stb_image.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/i18n/text.h"
#include "common/image/image_io.h"
#include "common/params/params.h"

namespace cglab {

namespace {

// What stb_image cannot read: the formats it can (the native codec, OpenImageIO, reads EXR and TIFF too)
InputError unreadable(const std::string& path, const char* why) {
  return InputError(trf("image '%s' cannot be read (%s); give a PNG, JPEG, BMP or TGA file", path.c_str(), why));
}

std::vector<unsigned char> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(trf("image '%s' cannot be opened; check its path", path.c_str()));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t bigEndian(const unsigned char* p) { return std::uint32_t(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3]; }

// A PNG's tEXt chunks (keyword, NUL, Latin-1 text) and uncompressed iTXt ones (keyword, NUL, flag, method,
// language, NUL, translated keyword, NUL, UTF-8 text); nothing for another format.
Metadata pngText(const std::vector<unsigned char>& file) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Metadata meta;
  if (file.size() < 8 || !std::equal(kSignature, kSignature + 8, file.begin())) return meta;
  for (size_t at = 8; at + 12 <= file.size();) {
    const size_t length = bigEndian(&file[at]);
    if (length > file.size() - at - 12) break;
    const std::string type(file.begin() + long(at) + 4, file.begin() + long(at) + 8);
    const std::string data(file.begin() + long(at) + 8, file.begin() + long(at + 8 + length));
    at += 12 + length;
    const size_t nul = data.find('\0');
    if (nul == std::string::npos) continue;
    if (type == "tEXt") {
      meta[data.substr(0, nul)] = data.substr(nul + 1);
    } else if (type == "iTXt" && nul + 2 < data.size() && data[nul + 1] == 0) {
      const size_t language = data.find('\0', nul + 3), translated = language == std::string::npos ? language : data.find('\0', language + 1);
      if (translated != std::string::npos) meta[data.substr(0, nul)] = data.substr(translated + 1);
    } else if (type == "IEND") {
      break;
    }
  }
  return meta;
}

Image stbRead(const std::string& path) {
  const std::vector<unsigned char> file = slurp(path);
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(file.data(), int(file.size()), &w, &h, &n))
    throw unreadable(path, stbi_failure_reason());
  if (w < 1 || h < 1 || n < 1)
    throw InputError(trf("image '%s' has no pixels (%dx%d, %d channels); replace it", path.c_str(), w, h, n));
  if (w > kMaxImageSide || h > kMaxImageSide || (long long)w * h > kMaxImagePixels)
    throw InputError(trf("image '%s' is %dx%d px; CG Lab reads up to %d px a side and %d Mpixel: scale it down",
                         path.c_str(), w, h, int(kMaxImageSide), int(kMaxImagePixels >> 20)));
  Image img;
  img.width = w, img.height = h, img.channels = n;
  img.bits = stbi_is_16_bit_from_memory(file.data(), int(file.size())) ? 16 : 8;
  img.pixels.resize(size_t(w) * h * n);
  // values as stored, scaled to [0, 1] as OpenImageIO scales them
  if (img.bits == 16) {
    std::uint16_t* px = stbi_load_16_from_memory(file.data(), int(file.size()), &w, &h, &n, 0);
    if (!px) throw InputError(trf("image '%s' is corrupt (%s); re-create or replace it", path.c_str(), stbi_failure_reason()));
    for (size_t k = 0; k < img.pixels.size(); ++k) img.pixels[k] = float(px[k]) / 65535.0f;
    stbi_image_free(px);
  } else {
    unsigned char* px = stbi_load_from_memory(file.data(), int(file.size()), &w, &h, &n, 0);
    if (!px) throw InputError(trf("image '%s' is corrupt (%s); re-create or replace it", path.c_str(), stbi_failure_reason()));
    for (size_t k = 0; k < img.pixels.size(); ++k) img.pixels[k] = float(px[k]) / 255.0f;
    stbi_image_free(px);
  }
  img.meta = pngText(file);
  return img;
}

Metadata stbMetadata(const std::string& path) { return pngText(slurp(path)); }

void chunk(std::string& png, const char* type, const std::string& data) {
  auto put32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) png += char((v >> shift) & 0xff);
  };
  put32(std::uint32_t(data.size()));
  const std::string body = type + data;
  png += body;
  put32(std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

// A PNG: the rows unfiltered (filter 0), zlib-compressed; 16-bit samples big-endian as PNG stores them.
void pngWrite(const std::string& path, int w, int h, int channels, int bits, const void* pixels, const Metadata& meta) {
  static const int kColourType[] = {0, 0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA by channel count
  const size_t sample = bits == 16 ? 2 : 1, row = size_t(w) * channels * sample;
  std::string raw;
  raw.reserve((row + 1) * size_t(h));
  const auto* bytes = static_cast<const unsigned char*>(pixels);
  for (int y = 0; y < h; ++y) {
    raw += '\0';
    for (size_t k = 0; k < row; k += sample)
      if (sample == 2) raw += char(bytes[y * row + k + 1]), raw += char(bytes[y * row + k]);  // little- to big-endian
      else raw += char(bytes[y * row + k]);
  }
  uLongf size = compressBound(uLong(raw.size()));
  std::string packed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 6) != Z_OK)
    throw std::runtime_error(trf("cannot write %s", path.c_str()));
  packed.resize(size);
  std::string png("\x89PNG\r\n\x1a\n", 8), header;
  for (const std::uint32_t v : {std::uint32_t(w), std::uint32_t(h)})
    for (int shift = 24; shift >= 0; shift -= 8) header += char((v >> shift) & 0xff);
  header += char(bits), header += char(kColourType[channels]), header += std::string(3, '\0');
  chunk(png, "IHDR", header);
  for (const auto& [key, value] : meta) chunk(png, "iTXt", key + std::string("\0\0\0\0\0", 5) + value);
  chunk(png, "IDAT", packed);
  chunk(png, "IEND", "");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(trf("cannot write %s", path.c_str()));
  const bool written = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  if (std::fclose(f) != 0 || !written) throw std::runtime_error(trf("cannot write %s", path.c_str()));
}

const bool kInstalled = installImageCodec({"stb_image", stbRead, stbMetadata, pngWrite});

}  // namespace

}  // namespace cglab
