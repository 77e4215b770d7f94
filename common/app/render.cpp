#include "common/app/render.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "common/gl/tier.h"

namespace cglab {

Renderer::Renderer() {
  glGenBuffers(1, &counterBuffer_);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, counterBuffer_);
  glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(Counters), nullptr, GL_DYNAMIC_READ);
}

Renderer::~Renderer() {
  if (pending_) glDeleteSync(static_cast<GLsync>(pending_->fence));
  glDeleteBuffers(1, &counterBuffer_);
}

FrameRecord Renderer::pass(Step& step, const ParamSet& p, gl::Framebuffer& fb, int aov, bool measure) {
  res_.beginFrame(measure, aov != 0, step.counters());
  fb.bind(aov != 0);
  fb.clear();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (measure) {
    const Counters zero{};
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, counterBuffer_);  // binds the generic point too
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof zero, zero.data());
  }
  Frame f{orbitCamera(p, float(fb.width()) / float(fb.height())), fb.width(), fb.height(), aov, res_, measure, {}};
  step.draw(p, f);
  return std::move(f.drawn);
}

FrameStats Renderer::drawFrame(Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool measure = m != Measure::None;
  if (measure && !gl::capabilities().storageBuffers)  // counters.glsl counts into one
    throw InputError(std::string("measuring a frame (the panel's notes, the counters) needs GL 4.3's storage buffers, "
                                 "which ") + gl::tierName(gl::capabilities().tier) + " lacks here; measure with --gl 4.5");
  if (measure && pending_) collect();  // one measured frame in flight at a time: the older one is dropped
  if (measure) timer_.begin();
  const size_t builtBefore = res_.built();
  FrameRecord drawn;
  try {
    drawn = pass(step, p, fb, 0, measure);
  } catch (...) {  // a step that throws (a broken asset, say) must not leave the timer query running
    if (measure) timer_.end();
    throw;
  }
  FrameStats s;
  if (measure) {
    timer_.end();
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // shader atomics become visible to the read-back
    pending_ = Pending{glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0), step.counters(), p, drawn, res_.built() != builtBefore};
    if (m == Measure::Now) s.measured = collect();
  }
  s.unmeasured = Measured(std::move(drawn));
  s.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.vertices = res_.vertices(), s.triangles = res_.triangles();
  s.bufferBytes = res_.meshBytes(), s.textureBytes = res_.textureBytes();
  s.errors = res_.errors();
  return s;
}

Measurement Renderer::collect() {
  Counters raw{};  // mapped, not glGetBufferSubData: OpenGL ES has only the map
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, counterBuffer_);
  const void* mapped = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, sizeof raw, GL_MAP_READ_BIT);
  if (!mapped) throw std::runtime_error("the frame's counters could not be read back (glMapBufferRange failed)");
  std::memcpy(raw.data(), mapped, sizeof raw);
  glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
  Measurement m{Measured(std::move(pending_->decls), raw, std::move(pending_->drawn)), timer_.ms(),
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
  pass(step, p, fb, aovIndex(aov), false);
  return fb.readAov();
}

void checkAovs(const Step& step, const std::vector<std::string>& aovs) {
  const auto have = step.aovs();
  for (const auto& a : aovs)
    if (std::find(have.begin(), have.end(), a) == have.end()) {
      std::string list;
      for (const auto& h : have) list += (list.empty() ? "" : ",") + h;
      throw InputError("--aov " + a + ": step " + step.info().id + " does not write it; choose from " + list);
    }
}

}  // namespace cglab
