// The image files of the commands, through OpenImageIO, which also reads and writes the lesson runtime's
// (its ImageCodec, installed in every program that links the commands). Writes are atomic.
#pragma once

#include <string>
#include <vector>

#include "common/image/image_io.h"

namespace cglab {

void writeExr(const std::string& path, int w, int h, const std::vector<float>& rgba);  // float32 RGBA

// An animated GIF of `frames` (same size, 1, 3 or 4 channels, values in [0,1]), shown at `fps` frames a second
// and looping forever. GIF has 256 colours a frame: for showing motion on a slide, not for measuring.
void writeAnimatedGif(const std::string& path, const std::vector<Image>& frames, int fps);

}  // namespace cglab
