// Images in memory, and the image files of the lesson runtime: a step's maps, the generated assets, the
// window's screenshot. The runtime reads and writes them through the codec its program installs
// (installImageCodec): OpenImageIO in the native programs (common/commands/image_files.cpp), the browser's own
// decoder in the web build, so that the runtime links without OpenImageIO (docs/architecture.md, "Two
// libraries"). Writes are atomic (common/os/atomic_file.h).
#pragma once

#include <cstdint>
#include <functional>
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
// Throws InputError naming the file when it is missing, not an image the codec reads, or larger than the
// limits above. Channels beyond the fourth (an EXR's depth, say) are not read.
Image readImage(const std::string& path);
Metadata readMetadata(const std::string& path);

// What a program gives the runtime to read and write image files with. `read` and `readMetadata` get a path
// that exists and throw InputError naming it for anything they cannot read, `read` checking the limits above
// before it takes any pixel memory; `writePng` writes `bits` (8 or 16) a channel, native-endian for 16, to
// `path`, a temporary file that the caller renames.
struct ImageCodec {
  const char* name;  // what decodes: "OpenImageIO"
  std::function<Image(const std::string& path)> read;
  std::function<Metadata(const std::string& path)> readMetadata;
  std::function<void(const std::string& path, int w, int h, int channels, int bits, const void* pixels,
                     const Metadata& meta)> writePng;
};
// For static registration in the program's own files. A program without one reads and writes no image file:
// each call throws InputError saying so.
bool installImageCodec(ImageCodec codec);

}  // namespace cglab
