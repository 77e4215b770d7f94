// What slides need from a sequence that `render --frames N -o BASE` wrote (BASE.0000.png ...): a filmstrip,
// chosen frames side by side in one PNG (a crop of each, enlarged, shows the shimmer as pixels that change),
// and an MP4 made by Debian's ffmpeg when it is installed (H.264: no palette, so no shimmer of its own, as a
// GIF's would add). Both are written atomically.
#pragma once

#include <string>

namespace cglab {

// Frame k of the sequence BASE, as render writes it: BASE.0000.png, BASE.0001.png, ...
std::string sequenceFrame(const std::string& base, int frame);

struct FilmstripSpec {
  int count = 6;                   // frames shown: 0, every, 2·every, ... while there are frames
  int every = 1;                   // 1: consecutive frames, where shimmer is a change from one to the next
  int x = 0, y = 0, w = 0, h = 0;  // the crop of each frame in pixels, from the top left; w or h 0: all of it
  int zoom = 1;                    // each pixel drawn zoom × zoom (replicated: no filter blurs the shimmer)
  int gap = 4;                     // white pixels between frames
};

// Checks a filmstrip of `frames` frames of w×h before they are rendered: the spec's numbers, the crop inside the
// frames and the strip's size (InputError, the same writeFilmstrip throws).
void checkFilmstrip(int frames, int w, int h, const FilmstripSpec& spec);

// The first `frames` frames of BASE as one row in `out` (PNG, with the first frame's metadata and the strip's
// own). Throws InputError for a missing frame, frames of different sizes or a crop outside them.
void writeFilmstrip(const std::string& base, int frames, const FilmstripSpec& spec, const std::string& out);

bool haveFfmpeg();  // an executable `ffmpeg` on PATH

// The first `frames` frames of BASE as an MP4 at `fps` frames a second (H.264, yuv420p, CRF 16, sizes padded
// to even). Throws InputError when ffmpeg is not installed (the message says apt-get install ffmpeg) or
// fails (its last message).
void writeMp4(const std::string& base, int frames, double fps, const std::string& out);

}  // namespace cglab
