#include "common/lesson/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/gl/tier.h"
#include "common/i18n/text.h"

namespace cglab {

bool measuringPossible() { return countingOfThisGl() == Counting::Atomics || gl::capabilities().floatColorTargets; }

Renderer::Renderer() {
  if (countingOfThisGl() != Counting::Atomics) return;  // counted per pixel instead
  glGenBuffers(1, &counterBuffer_);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, counterBuffer_);
  glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(Counters), nullptr, GL_DYNAMIC_READ);
}

Renderer::~Renderer() {
  if (pending_) glDeleteSync(static_cast<GLsync>(pending_->fence));
  if (counterBuffer_) glDeleteBuffers(1, &counterBuffer_);
}

FrameRecord Renderer::pass(Step& step, const ParamSet& p, gl::Framebuffer& fb, int aov, bool measured, int counting,
                           bool newFrame) {
  if (newFrame) res_.beginFrame(aov != 0, step.counters(), counting);
  else res_.beginPass(aov != 0, step.counters(), counting);
  fb.bind(aov != 0 || counting >= 0);  // per pixel, the counts go where an AOV would
  fb.clear();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (counting == Resources::kAtomics) {
    const Counters zero{};
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, counterBuffer_);  // binds the generic point too
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof zero, zero.data());
  }
  Frame f{orbitCamera(p, float(fb.width()) / float(fb.height())), fb.width(), fb.height(), aov, res_, measured, {}};
  step.draw(p, f);
  return std::move(f.drawn);
}

namespace {

// The per-pixel counts of one counter, summed as the atomics would have: events and sums added (in double:
// a frame's pixels are far below 2^53), the largest kept with a NaN winning, then stored in the atomics'
// slots (counters.glsl): a count, the 64-bit fixed-point sum, the float's bits.
void storeAsAtomics(const CounterDecl& d, size_t slot, const std::vector<float>& rgba, int component, Counters& raw) {
  double total = 0;
  float largest = 0;
  for (size_t i = size_t(component); i < rgba.size(); i += 4) {
    const float x = rgba[i];
    total += x;
    if (!std::isnan(largest) && (std::isnan(x) || x > largest)) largest = x;
  }
  const double limit = 4294967295.0;
  switch (d.kind) {
    case CounterDecl::Events: raw[slot] = unsigned(std::clamp(std::round(total), 0.0, limit)); break;
    case CounterDecl::Sum: {
      const double whole = std::clamp(std::floor(total), 0.0, limit);
      raw[slot] = unsigned(std::clamp(std::floor((total - whole) * 4294967296.0), 0.0, limit));
      raw[slot + 1] = unsigned(whole);
      break;
    }
    case CounterDecl::Max: std::memcpy(&raw[slot], &largest, sizeof largest); break;
  }
}

}  // namespace

Counters Renderer::countPerPixel(Step& step, const ParamSet& p, int width, int height) {
  if (!countTarget_ || countTarget_->width() != width || countTarget_->height() != height)
    countTarget_ = std::make_unique<gl::Framebuffer>(width, height);
  const std::vector<CounterDecl>& decls = step.counters();
  const std::vector<size_t> slots = Measured::slots(decls);
  Counters raw{};
  for (size_t group = 0; group * 4 < decls.size(); ++group) {
    pass(step, p, *countTarget_, 0, true, int(group), false);
    const std::vector<float> counts = countTarget_->readAov();
    for (size_t k = group * 4; k < std::min(decls.size(), group * 4 + 4); ++k)
      if (decls[k].fragmentStage) storeAsAtomics(decls[k], slots[k], counts, int(k % 4), raw);
  }
  return raw;
}

FrameStats Renderer::drawFrame(Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool measure = m != Measure::None;
  const Counting counting = countingOfThisGl();
  if (measure && !measuringPossible())
    throw InputError(trf("measuring a frame (the panel's notes, the counters) on %s counts per pixel into float colour "
                         "targets, which this GL lacks (EXT_color_buffer_float); measure on a GL that has them, or with "
                         "--gl 4.5",
                         gl::tierName(gl::capabilities().tier)));
  if (measure && pending_) collect();  // one measured frame in flight at a time: the older one is dropped
  if (measure) timer_.begin();
  const size_t builtBefore = res_.built();
  FrameRecord drawn;
  try {
    const bool atomics = measure && counting == Counting::Atomics;
    drawn = pass(step, p, fb, 0, measure, atomics ? Resources::kAtomics : Resources::kNotCounting);
  } catch (...) {  // a step that throws (a broken asset, say) must not leave the timer query running
    if (measure) timer_.end();
    throw;
  }
  FrameStats s;
  if (measure) {
    timer_.end();  // the frame as shown; counting per pixel comes after, in passes of its own
    std::optional<Counters> perPixel;
    if (counting == Counting::PerPixel) perPixel = countPerPixel(step, p, fb.width(), fb.height());
    else glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // shader atomics become visible to the read-back
    pending_ = Pending{glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0), step.counters(), p, drawn,
                       res_.built() != builtBefore, perPixel};
    if (perPixel) fb.bind();  // the frame's own framebuffer again, as a caller drawing on (the panel) expects
    if (m == Measure::Now) s.measured = collect();
  }
  s.unmeasured = Measured(std::move(drawn));
  s.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.vertices = res_.vertices(), s.triangles = res_.triangles();
  s.bufferBytes = res_.meshBytes(), s.textureBytes = res_.textureBytes();
  s.errors = res_.errors();
  s.inputNotes = res_.inputNotes();
  return s;
}

Measurement Renderer::collect() {
  Counters raw{};
  if (pending_->perPixel) {
    raw = *pending_->perPixel;
  } else {  // mapped, not glGetBufferSubData: OpenGL ES has only the map
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counterBuffer_);
    const void* mapped = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, sizeof raw, GL_MAP_READ_BIT);
    if (!mapped) throw std::runtime_error(tr("the frame's counters could not be read back (glMapBufferRange failed)"));
    std::memcpy(raw.data(), mapped, sizeof raw);
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
  }
  const Counting by = pending_->perPixel ? Counting::PerPixel : Counting::Atomics;
  Measurement m{Measured(std::move(pending_->decls), raw, std::move(pending_->drawn), by), timer_.ms(),
                std::move(pending_->params), pending_->built};
  glDeleteSync(static_cast<GLsync>(pending_->fence));
  pending_.reset();
  return m;
}

std::optional<Measurement> Renderer::poll() {
  if (!pending_) return std::nullopt;
  const GLenum state = glClientWaitSync(static_cast<GLsync>(pending_->fence), GL_SYNC_FLUSH_COMMANDS_BIT, 0);
  if (state != GL_ALREADY_SIGNALED && state != GL_CONDITION_SATISFIED) return std::nullopt;
  return collect();
}

std::vector<float> Renderer::renderAov(Step& step, const ParamSet& p, gl::Framebuffer& fb, const std::string& aov) {
  checkAovs(step, {aov});
  pass(step, p, fb, aovIndex(aov), false, Resources::kNotCounting);
  return fb.readAov();
}

void checkAovs(const Step& step, const std::vector<std::string>& aovs) {
  const auto have = step.aovs();
  for (const auto& a : aovs)
    if (std::find(have.begin(), have.end(), a) == have.end()) {
      std::string list;
      for (const auto& h : have) list += (list.empty() ? "" : ",") + h;
      throw InputError(trf("--aov %s: step %s does not write it; choose from %s", a.c_str(), step.info().id.c_str(),
                           list.c_str()));
    }
}

}  // namespace cglab
