// Every image read and write goes through OpenImageIO. Writes are atomic (common/os/atomic_file.h).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cglab {

using Metadata = std::map<std::string, std::string>;  // PNG text chunks

void writePng(const std::string& path, int w, int h, int channels, const std::vector<unsigned char>& pixels,
              const Metadata& meta = {});
// The same at 16 bits a channel (values 0..65535), e.g. RGB16 normal maps and 16-bit height maps.
void writePng16(const std::string& path, int w, int h, int channels, const std::vector<std::uint16_t>& pixels,
                const Metadata& meta = {});
void writeExr(const std::string& path, int w, int h, const std::vector<float>& rgba);  // float32 RGBA
struct Image {
  int width = 0, height = 0, channels = 0;
  int bits = 8;               // bits per channel in the file (8, 16, 32 for float)
  std::vector<float> pixels;  // top row first, values as stored (8-bit scaled to [0,1])
  Metadata meta;
  bool floating = false;      // the file stores floats (half or float, e.g. EXR): values may be signed or > 1
};
// The largest image read: 16384 px a side (GL_MAX_TEXTURE_SIZE on llvmpipe) and 64 Mpixel, so that the
// float copy (16 bytes a texel for RGBA) stays at 1 GiB. Checked from the header, before any pixel memory.
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 1LL << 26;
// Throws InputError naming the file when it is missing, not an image OpenImageIO reads, or larger than the
// limits above. Channels beyond the fourth (an EXR's depth, say) are not read.
Image readImage(const std::string& path);
Metadata readMetadata(const std::string& path);

// An animated GIF of `frames` (same size, 1, 3 or 4 channels, values in [0,1]), shown at `fps` frames a second
// and looping forever. GIF has 256 colours a frame: for showing motion on a slide, not for measuring.
void writeAnimatedGif(const std::string& path, const std::vector<Image>& frames, int fps);

}  // namespace cglab
