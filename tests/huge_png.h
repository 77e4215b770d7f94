// A PNG that declares a huge size in a few dozen bytes, for the tests of input limits.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <string>

namespace cglab::test {

inline void pngChunk(std::string& png, const std::string& type, const std::string& data) {
  auto be32 = [&](uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) png += char((v >> s) & 0xff);
  };
  be32(uint32_t(data.size()));
  const std::string body = type + data;
  png += body;
  be32(uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

// A valid PNG header declaring w×h grey pixels, then an empty data chunk: a few dozen bytes on disk whose
// decoded pixels would take w·h floats (the out-of-memory bait of a hostile upload). Written into the test
// folder; returns its path.
inline std::string hugePng(uint32_t w, uint32_t h) {
  std::string png = "\x89PNG\r\n\x1a\n", ihdr;
  for (uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) ihdr += char((v >> s) & 0xff);
  ihdr += std::string("\x08\x00\x00\x00\x00", 5);  // 8-bit grey, deflate, no filter method, no interlace
  pngChunk(png, "IHDR", ihdr);
  pngChunk(png, "IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8));  // an empty zlib stream
  pngChunk(png, "IEND", "");
  const std::string path = std::string(CGLAB_TEST_TMP) + "/huge_" + std::to_string(w) + "x" + std::to_string(h) + ".png";
  std::ofstream(path, std::ios::binary) << png;
  return path;
}

}  // namespace cglab::test
