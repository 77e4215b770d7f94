// A bad value never costs the picture: an image or mesh typed into the panel that cannot be read (a text file
// named .png, a broken .obj) is not drawn; the frame is drawn with the last value of that parameter that was,
// and the refusal is kept, with its reason, until the student changes the value. Every other parameter is
// drawn as set (the camera still orbits). Numbers and choices cannot fail here: the panel checks them first.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "common/lesson/render.h"

namespace cglab {

class LastGood {
 public:
  struct Refusal {
    std::string value, why;  // what was typed, and why it is not drawn
    std::string drawn;       // the value drawn instead
  };
  // The frame of `p`, its refused values replaced by the last good ones (before any frame, the defaults).
  // Throws InputError only when there is nothing to fall back on: a default that does not read.
  FrameStats draw(Renderer& r, Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m);
  // Parameter name -> its refusal, for the panel.
  const std::map<std::string, Refusal>& refused() const { return refused_; }

 private:
  std::optional<ParamSet> good_;  // the values of the last frame drawn
  std::map<std::string, Refusal> refused_;
  ParamSet shown_;                // p with the refusals applied (its capacity kept from frame to frame)
};

}  // namespace cglab
