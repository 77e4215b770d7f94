// The one render path: a step drawn into a framework-owned Framebuffer, used by the window, headless
// renders, tests and the benchmark alike.
#pragma once

#include <string>
#include <vector>

#include "common/app/step.h"
#include "common/gl/framebuffer.h"

namespace cglab {

struct FrameStats {
  size_t vertices = 0, triangles = 0, bufferBytes = 0, textureBytes = 0;
  double cpuMs = 0, gpuMs = 0;
  Counters counters{};
  std::vector<std::string> errors;  // shader compile errors, file:line
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  // The shaded colour pass into fb (attachment 0). Counters are read back after the pass, or with
  // setLateCounters(true) those of the previous frame, so that a loop never waits for the frame it
  // just submitted (the window; measured +7..20 % per frame otherwise).
  FrameStats drawFrame(Step& step, const ParamSet& p, gl::Framebuffer& fb);
  void setLateCounters(bool late) { lateCounters_ = late; }
  // One AOV pass: returns RGBA32F, top row first, A = coverage. `aov` must be one the step lists.
  std::vector<float> renderAov(Step& step, const ParamSet& p, gl::Framebuffer& fb, const std::string& aov);
  Resources& resources() { return res_; }
  const FrameStats& last() const { return last_; }

 private:
  void pass(Step& step, const ParamSet& p, gl::Framebuffer& fb, int aov);
  Resources res_;
  gl::GpuTimer timer_;
  unsigned counterBuffers_[2] = {};  // this frame's and the previous frame's
  unsigned long frame_ = 0;
  bool lateCounters_ = false;
  FrameStats last_;
};

// Throws InputError unless every name is an AOV of the contract that the step writes.
void checkAovs(const Step& step, const std::vector<std::string>& aovs);

}  // namespace cglab
