#include "common/image/image_io.h"

#include <filesystem>
#include <optional>

#include "common/i18n/text.h"
#include "common/os/atomic_file.h"
#include "common/params/params.h"

namespace cglab {

namespace {

std::optional<ImageCodec>& installed() {
  static std::optional<ImageCodec> codec;
  return codec;
}

const ImageCodec& codecFor(const std::string& path) {
  if (!installed())
    throw InputError(trf("image '%s': this program was built without an image codec and reads or writes no image "
                         "file; use cglab, or a build that installs one (installImageCodec)", path.c_str()));
  return *installed();
}

void requireFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(trf("image '%s' does not exist; check the path", path.c_str()));
}

void write(const std::string& path, int w, int h, int channels, int bits, const void* pixels, const Metadata& meta) {
  const ImageCodec& codec = codecFor(path);
  writeAtomically(path, [&](const std::string& tmp) { codec.writePng(tmp, w, h, channels, bits, pixels, meta); });
}

}  // namespace

bool installImageCodec(ImageCodec codec) {
  installed() = std::move(codec);
  return true;
}

Image readImage(const std::string& path) {
  const ImageCodec& codec = codecFor(path);
  requireFile(path);
  return codec.read(path);
}

Metadata readMetadata(const std::string& path) {
  const ImageCodec& codec = codecFor(path);
  requireFile(path);
  return codec.readMetadata(path);
}

void writePng(const std::string& path, int w, int h, int channels, const std::vector<unsigned char>& pixels,
              const Metadata& meta) {
  write(path, w, h, channels, 8, pixels.data(), meta);
}

void writePng16(const std::string& path, int w, int h, int channels, const std::vector<std::uint16_t>& pixels,
                const Metadata& meta) {
  write(path, w, h, channels, 16, pixels.data(), meta);
}

}  // namespace cglab
