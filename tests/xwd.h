// The X screen as the window tests take it (`xwd -root` under Xvfb), read into an Image.
#pragma once

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/image/image_io.h"

namespace cglab::test {

// The X screen as `xwd -root` wrote it: 32-bit ZPixmap pixels, least significant byte first, red in
// 0xff0000 (Xvfb's depth 24); as RGB floats, top row first. Fails the test for any other layout.
inline Image readXwd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto field = [&](size_t k) {  // the header's 32-bit big-endian fields
    return k * 4 + 4 <= d.size() ? uint32_t(d[4 * k]) << 24 | uint32_t(d[4 * k + 1]) << 16 | uint32_t(d[4 * k + 2]) << 8 | d[4 * k + 3] : 0u;
  };
  Image img;
  const uint32_t header = field(0), format = field(2), byteOrder = field(7), bitsPerPixel = field(11),
                 bytesPerLine = field(12), redMask = field(14), colours = field(19);
  img.width = int(field(4)), img.height = int(field(5)), img.channels = 3;
  const size_t start = size_t(header) + size_t(colours) * 12;
  EXPECT_TRUE(format == 2 && byteOrder == 0 && bitsPerPixel == 32 && redMask == 0xff0000 &&
              start + size_t(bytesPerLine) * img.height <= d.size())
      << path << ": not the 32-bit LSB-first ZPixmap of Xvfb's depth 24 (format " << format << ", byte order "
      << byteOrder << ", " << bitsPerPixel << " bits, red mask " << redMask << ")";
  if (::testing::Test::HasFailure()) return {};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c : {2, 1, 0}) img.pixels.push_back(d[start + size_t(y) * bytesPerLine + 4 * size_t(x) + c] / 255.0f);
  return img;
}

}  // namespace cglab::test
