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
  void remember(const ParamSet& p);  // p's images and meshes as the last good ones
  // The image and mesh values of the last frame drawn (before any frame: the defaults), and the revision of
  // its parameters: a frame of the same revision changes nothing to remember (a camera drag copies nothing).
  std::map<std::string, std::string> good_;
  std::optional<unsigned long> goodRevision_;
  bool started_ = false;
  std::map<std::string, Refusal> refused_;
  ParamSet shown_;                // p with the refusals applied (its capacity kept from frame to frame)
};

}  // namespace cglab
