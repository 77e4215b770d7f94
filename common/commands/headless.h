// Headless rendering (EGL surfaceless): a step with its parameters into PNG + EXR AOV files.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/lesson/render.h"
#include "common/commands/headless_context.h"
#include "common/image/image_io.h"
#include "common/measure/shimmer.h"

namespace cglab {

struct RenderJob {
  std::string step;
  std::vector<std::string> sets;  // "name=value"
  int width = 640, height = 480;
  std::vector<std::string> aovs;
  std::string out;  // base path: OUT.png, OUT.<aov>.exr
  int frames = 0;   // > 0: a sequence OUT.0000.png ..., the step's `time` advancing by dt per frame
  double dt = 1.0 / 30;
  // also OUT.counters.json: the frame measured (its counters by name, null where not counted, and how they
  // were counted) with the panel's notes of it
  bool counters = false;
};

// A step made ready to render: validated parameters, checked AOVs. Throws InputError before any GL work.
struct PreparedStep {
  std::unique_ptr<Step> step;
  ParamSet params;
};
PreparedStep prepare(const std::string& step, const std::vector<std::string>& sets);

// The PNG metadata of a render: step, every parameter, size, renderer, version.
Metadata renderMetadata(const Step& step, const ParamSet& p, int w, int h);
// Back from metadata to --set assignments; throws InputError when the PNG carries no cglab metadata.
RenderJob jobFromMetadata(const Metadata& m);

// One headless context and renderer for the process (created on first use).
class Headless {
 public:
  static Headless& get();
  Renderer& renderer() { return *renderer_; }
  const char* backendName() const { return context_.backendName(); }  // EGL, or GLFW's hidden window
  // Draws the colour pass, measured as `m` says; throws InputError when the step's shaders do not compile
  // (file:line).
  FrameStats draw(Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m = Measure::None);

 private:
  Headless();
  gl::HeadlessContext context_;
  std::unique_ptr<Renderer> renderer_;
};

// Frames of `step` drawn by Headless::draw, a framebuffer kept per size: what the shimmer measurements of
// `cglab bench 10.4` and the tests draw with (common/measure/shimmer.h).
RenderColor headlessColor(const std::string& step);

// Validates everything (a sequence's last time included), renders, then writes OUT.png and one OUT.<aov>.exr
// per AOV (per frame with --frames). `extra` is added to each PNG's metadata. Returns the files written; when
// it throws, the files of the frames before are removed: a failed sequence leaves nothing.
std::vector<std::string> render(const RenderJob& job, const Metadata& extra = {});
// Removes the files (ignoring any that are gone): what a sequence wrote when a later step fails.
void removeFiles(const std::vector<std::string>& files);

}  // namespace cglab
