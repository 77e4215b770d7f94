#include "common/commands/sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/i18n/text.h"
#include "common/image/image_io.h"
#include "common/os/atomic_file.h"
#include "common/os/process.h"
#include "common/params/params.h"

namespace cglab {

namespace fs = std::filesystem;

std::string sequenceFrame(const std::string& base, int frame) {
  char num[16];
  std::snprintf(num, sizeof num, ".%04d", frame);
  return base + num + ".png";
}

namespace {

// The frames a strip shows, after checking the spec's own numbers.
int shownFrames(int frames, const FilmstripSpec& spec) {
  if (spec.count < 1 || spec.every < 1 || spec.zoom < 1 || spec.zoom > 64 || spec.gap < 0)
    throw InputError(tr("filmstrip: count, every and zoom (1..64) must be at least 1 and gap at least 0"));
  return std::min(spec.count, (frames + spec.every - 1) / spec.every);
}

}  // namespace

void checkFilmstrip(int frames, int fw, int fh, const FilmstripSpec& spec) {
  const int shown = shownFrames(frames, spec);
  if (shown < 1) throw InputError(tr("filmstrip: no frames; render with --frames N first"));
  const int cw = spec.w > 0 ? spec.w : fw - spec.x, ch = spec.h > 0 ? spec.h : fh - spec.y;
  if (spec.x < 0 || spec.y < 0 || cw < 1 || ch < 1 || spec.x + cw > fw || spec.y + ch > fh)
    throw InputError(trf("filmstrip: crop %d,%d %dx%d lies outside the %dx%d frames; give one inside them", spec.x, spec.y,
                         cw, ch, fw, fh));
  const long long w = shown * (long long)cw * spec.zoom + (shown - 1LL) * spec.gap, h = (long long)ch * spec.zoom;
  if (w > 16384 || h > 16384)
    throw InputError(trf("filmstrip: %lldx%lld px is too large (16384 a side); show fewer frames, crop or zoom less, or "
                         "render smaller",
                         w, h));
}

void writeFilmstrip(const std::string& base, int frames, const FilmstripSpec& spec, const std::string& out) {
  const int shown = shownFrames(frames, spec);
  if (shown < 1) throw InputError(tr("filmstrip: no frames; render with --frames N first"));
  std::vector<Image> images;
  for (int k = 0; k < shown; ++k) {
    images.push_back(readImage(sequenceFrame(base, k * spec.every)));  // InputError naming a missing frame
    if (images.back().width != images[0].width || images.back().height != images[0].height)
      throw InputError(trf("filmstrip: %s differs in size from frame 0", sequenceFrame(base, k * spec.every).c_str()));
  }
  const int fw = images[0].width, fh = images[0].height;
  checkFilmstrip(frames, fw, fh, spec);
  const int cw = spec.w > 0 ? spec.w : fw - spec.x, ch = spec.h > 0 ? spec.h : fh - spec.y;
  const int tile = cw * spec.zoom, w = shown * tile + (shown - 1) * spec.gap, h = ch * spec.zoom;
  std::vector<unsigned char> rgb(size_t(w) * h * 3, 255);
  for (int k = 0; k < shown; ++k) {
    const Image& img = images[size_t(k)];
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < tile; ++x) {
        const float* src = &img.pixels[(size_t(spec.y + y / spec.zoom) * fw + size_t(spec.x + x / spec.zoom)) * img.channels];
        unsigned char* dst = &rgb[(size_t(y) * w + size_t(k * (tile + spec.gap) + x)) * 3];
        for (int c = 0; c < 3; ++c)
          dst[c] = (unsigned char)std::lround(std::clamp(src[std::min(c, img.channels - 1)], 0.0f, 1.0f) * 255);
      }
  }
  Metadata meta = images[0].meta;
  std::ostringstream what;
  what << shown << " frames of " << base << ", every " << spec.every << ", crop " << spec.x << "," << spec.y << " "
       << cw << "x" << ch << ", zoom " << spec.zoom;
  meta["cglab.filmstrip"] = what.str();
  writePng(out, w, h, 3, rgb, meta);
}

bool haveFfmpeg() { return !findExecutable("ffmpeg").empty(); }

void writeMp4(const std::string& base, int frames, double fps, const std::string& out) {
  if (!haveFfmpeg()) throw InputError(tr("mp4: ffmpeg is not installed; apt-get install ffmpeg, or drop the MP4"));
  if (frames < 1 || !(fps > 0) || !std::isfinite(fps)) throw InputError(tr("mp4: needs at least one frame and fps > 0"));
  if (!fs::exists(sequenceFrame(base, 0)))
    throw InputError(trf("mp4: no frame %s; render it first", sequenceFrame(base, 0).c_str()));
  std::string pattern;  // ffmpeg's image-sequence pattern: a literal % is %%
  for (char c : base) pattern += c == '%' ? std::string("%%") : std::string(1, c);
  pattern += ".%04d.png";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  writeAtomically(out, [&](const std::string& tmp) {
    const std::string log = tmp + ".log";
    std::vector<std::string> args = {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                     "-framerate", rate, "-start_number", "0", "-i", pattern,
                                     "-frames:v", std::to_string(frames),
                                     "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",  // yuv420p needs even sizes
                                     "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "16",
                                     "-movflags", "+faststart", "-f", "mp4", tmp};
    // its messages go to a log, of which the last line explains a failure
    const Finished ffmpeg = runProcess({.argv = args, .stdoutFile = "/dev/null", .stderrFile = log});
    std::string last, line;
    for (std::ifstream in(log); std::getline(in, line);) last = line.empty() ? last : line;
    std::error_code ec;
    fs::remove(log, ec);
    if (!ffmpeg.succeeded() || !fs::exists(tmp))
      throw InputError(last.empty() ? tr("mp4: ffmpeg failed") : trf("mp4: ffmpeg failed: %s", last.c_str()));
  });
}

}  // namespace cglab
