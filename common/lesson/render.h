// The one render path: a step drawn into a framework-owned Framebuffer, used by the window, headless
// renders, tests and the benchmark alike.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/lesson/step.h"
#include "common/gl/framebuffer.h"

namespace cglab {

// What a frame pays for measuring (docs/architecture.md, "Measuring"):
//   None:  nothing: its programs count nothing (MEASURE 0) and no GPU timer runs; what a student watches
//   Now:   counters and GPU time, read back after the pass (waits for it): renders, tests and benches that report
//   Later: counters and GPU time, collected by a later poll() once the GPU is done: the window (it waits only
//          where GpuTimer times by the clock: llvmpipe, whose present waits for the frame anyway)
enum class Measure { None, Now, Later };

// Whether this GL can measure a frame: with atomics, or per pixel where float colour targets exist.
bool measuringPossible();

// The counters and GPU time of one measured frame, and the parameters it was drawn with.
struct Measurement {
  Measured counters;
  double gpuMs = 0;
  ParamSet params;
  bool built = false;  // the frame built a mesh or program or read a map: gpuMs includes that (the window measures again)
};

struct FrameStats {
  size_t vertices = 0, triangles = 0, bufferBytes = 0, textureBytes = 0;
  double cpuMs = 0;                 // submitting the frame
  std::optional<Measurement> measured;  // with Measure::Now
  Measured unmeasured;              // the frame's Frame::drawn without counters: its notes when not measured
  std::vector<std::string> errors;  // shader compile errors, file:line
  std::vector<Note> inputNotes;     // Resources::inputNotes
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  // The shaded colour pass into fb (attachment 0), measured as `m` says.
  FrameStats drawFrame(Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m = Measure::None);
  // The measurement of the last Measure::Later frame, once the GPU has finished it; never waits.
  std::optional<Measurement> poll();
  bool measurementPending() const { return pending_.has_value(); }
  // One AOV pass: returns RGBA32F, top row first, A = coverage. `aov` must be one the step lists.
  std::vector<float> renderAov(Step& step, const ParamSet& p, gl::Framebuffer& fb, const std::string& aov);
  Resources& resources() { return res_; }

 private:
  // One pass of the step into fb -> Frame::drawn. `measured`: the frame is a measured one (Frame::measured);
  // `counting`: how its programs count (Resources::kNotCounting, kAtomics or a group counted per pixel).
  FrameRecord pass(Step& step, const ParamSet& p, gl::Framebuffer& fb, int aov, bool measured, int counting,
                   bool newFrame = true);
  // Per pixel: the frame again, once per group of four counters, into countTarget_, summed on the CPU into the
  // layout the atomics leave (Measured decodes both alike).
  Counters countPerPixel(Step& step, const ParamSet& p, int width, int height);
  Measurement collect();  // reads the counters and the timer of the pending frame (waits for it)
  Resources res_;
  gl::GpuTimer timer_;
  unsigned counterBuffer_ = 0;                  // with atomics
  std::unique_ptr<gl::Framebuffer> countTarget_;  // per pixel: the counts in its RGBA32F attachment 1
  struct Pending {  // a measured frame not yet read back
    void* fence;
    std::vector<CounterDecl> decls;
    ParamSet params;
    FrameRecord drawn;
    bool built;
    std::optional<Counters> perPixel;  // counted per pixel: already summed
  };
  std::optional<Pending> pending_;
};

// Throws InputError unless every name is an AOV of the contract that the step writes.
void checkAovs(const Step& step, const std::vector<std::string>& aovs);

}  // namespace cglab
