#include "common/app/render.h"

#include <algorithm>
#include <chrono>

namespace cglab {

Renderer::Renderer() {
  glCreateBuffers(2, counterBuffers_);
  for (unsigned b : counterBuffers_) glNamedBufferStorage(b, sizeof(Counters), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

Renderer::~Renderer() { glDeleteBuffers(2, counterBuffers_); }

void Renderer::pass(Step& step, const ParamSet& p, gl::Framebuffer& fb, int aov) {
  res_.beginFrame();
  fb.bind(aov != 0);
  fb.clear();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  const Counters zero{};
  const unsigned counters = counterBuffers_[frame_ % 2];
  glNamedBufferSubData(counters, 0, sizeof zero, zero.data());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, counters);
  Frame f{orbitCamera(p, float(fb.width()) / float(fb.height())), fb.width(), fb.height(), aov, res_};
  step.draw(p, f);
}

FrameStats Renderer::drawFrame(Step& step, const ParamSet& p, gl::Framebuffer& fb) {
  const auto t0 = std::chrono::steady_clock::now();
  res_.reloadChanged();
  timer_.begin();
  try {
    pass(step, p, fb, 0);
  } catch (...) {  // a step that throws (a broken asset, say) must not leave the timer query running
    timer_.end();
    throw;
  }
  timer_.end();
  FrameStats s;
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // shader atomics become visible to the read-back
  if (!lateCounters_ || frame_ > 0)  // waits for the pass that wrote them: this one, or the previous one
    glGetNamedBufferSubData(counterBuffers_[(frame_ + (lateCounters_ ? 1 : 0)) % 2], 0, sizeof s.counters,
                            s.counters.data());
  ++frame_;
  s.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.gpuMs = timer_.lastMs();
  s.vertices = res_.vertices(), s.triangles = res_.triangles();
  s.bufferBytes = res_.meshBytes(), s.textureBytes = res_.textureBytes();
  s.errors = res_.errors();
  return last_ = s;
}

std::vector<float> Renderer::renderAov(Step& step, const ParamSet& p, gl::Framebuffer& fb, const std::string& aov) {
  checkAovs(step, {aov});
  pass(step, p, fb, aovIndex(aov));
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
