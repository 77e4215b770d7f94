#include "common/commands/image_files.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "common/i18n/text.h"
#include "common/os/atomic_file.h"
#include "common/params/params.h"

namespace cglab {

using namespace OIIO;

namespace {

void writeWith(const std::string& path, const ImageSpec& spec, const void* data) {
  auto out = ImageOutput::create(path);
  if (!out) throw std::runtime_error(trf("OpenImageIO cannot write %s: %s", path.c_str(), geterror().c_str()));
  if (!out->open(path, spec) || !out->write_image(spec.format, data) || !out->close())
    throw std::runtime_error(trf("OpenImageIO failed writing %s: %s", path.c_str(), out->geterror().c_str()));
}

}  // namespace

void writeAnimatedGif(const std::string& path, const std::vector<Image>& frames, int fps) {
  if (frames.empty()) throw InputError(trf("animation %s: no frames; export the sequence first", path.c_str()));
  const Image& first = frames.front();
  for (const Image& f : frames)
    if (f.width != first.width || f.height != first.height || f.channels != first.channels)
      throw InputError(trf("animation %s: the frames differ in size or channels; export them again", path.c_str()));
  writeAtomically(path, [&](const std::string& tmp) {
    auto out = ImageOutput::create(tmp);
    if (!out || !out->supports("multiimage")) throw std::runtime_error(trf("OpenImageIO cannot write animated %s", path.c_str()));
    ImageSpec spec(first.width, first.height, first.channels, TypeDesc::UINT8);
    spec.attribute("FramesPerSecond", TypeRational, std::array<int, 2>{fps, 1}.data());
    spec.attribute("oiio:LoopCount", 0);  // forever
    const std::vector<ImageSpec> specs(frames.size(), spec);
    if (!out->open(tmp, int(specs.size()), specs.data())) throw std::runtime_error("OpenImageIO: " + out->geterror());
    for (size_t i = 0; i < frames.size(); ++i) {
      if (i > 0 && !out->open(tmp, spec, ImageOutput::AppendSubimage)) throw std::runtime_error("OpenImageIO: " + out->geterror());
      if (!out->write_image(TypeDesc::FLOAT, frames[i].pixels.data())) throw std::runtime_error("OpenImageIO: " + out->geterror());
    }
    if (!out->close())
      throw std::runtime_error(trf("OpenImageIO failed writing %s: %s", path.c_str(), out->geterror().c_str()));
  });
}

void writeExr(const std::string& path, int w, int h, const std::vector<float>& rgba) {
  writeAtomically(path, [&](const std::string& tmp) {
    ImageSpec spec(w, h, 4, TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    writeWith(tmp, spec, rgba.data());
  });
}

namespace {

Image oiioRead(const std::string& path) {
  // values as stored: OpenImageIO would otherwise multiply colour by alpha on read (a grey + alpha PNG,
  // which is what a two-channel RG normal map is, would come back with R·G for R)
  ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = ImageInput::open(path, &config);
  if (!in) throw InputError(trf("image '%s' cannot be read (%s); give a PNG, JPEG, EXR or TIFF file", path.c_str(), geterror().c_str()));
  const ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
    throw InputError(trf("image '%s' has no pixels (%dx%d, %d channels); replace it", path.c_str(), spec.width,
                         spec.height, spec.nchannels));
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide ||
      (long long)spec.width * spec.height > kMaxImagePixels)
    throw InputError(trf("image '%s' is %dx%d px; CG Lab reads up to %d px a side and %d Mpixel: scale it down",
                         path.c_str(), spec.width, spec.height, int(kMaxImageSide), int(kMaxImagePixels >> 20)));
  Image img;
  img.width = spec.width, img.height = spec.height, img.channels = std::min(spec.nchannels, 4);
  img.bits = int(spec.format.basesize()) * 8;
  img.floating = spec.format.is_floating_point();
  img.pixels.resize(size_t(img.width) * img.height * img.channels);
  if (!in->read_image(0, 0, 0, img.channels, TypeDesc::FLOAT, img.pixels.data()))
    throw InputError(trf("image '%s' is corrupt (%s); re-create or replace it", path.c_str(), in->geterror().c_str()));
  for (const auto& p : spec.extra_attribs)
    if (p.type() == TypeDesc::STRING) img.meta[p.name().string()] = p.get_string();
  return img;
}

Metadata oiioMetadata(const std::string& path) {
  auto in = ImageInput::open(path);
  if (!in) throw InputError(trf("image '%s' cannot be read (%s); give a PNG, JPEG, EXR or TIFF file", path.c_str(), geterror().c_str()));
  Metadata m;
  for (const auto& p : in->spec().extra_attribs)
    if (p.type() == TypeDesc::STRING) m[p.name().string()] = p.get_string();
  return m;
}

void oiioWritePng(const std::string& path, int w, int h, int channels, int bits, const void* pixels, const Metadata& meta) {
  ImageSpec spec(w, h, channels, bits == 16 ? TypeDesc::UINT16 : TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the values as given, never divided by alpha
  for (const auto& [k, v] : meta) spec.attribute(k, v);
  writeWith(path, spec, pixels);
}

// The runtime's image files (common/image/image_io.h) in every program that links the commands.
const bool kInstalled = installImageCodec({"OpenImageIO", oiioRead, oiioMetadata, oiioWritePng});

}  // namespace

}  // namespace cglab
