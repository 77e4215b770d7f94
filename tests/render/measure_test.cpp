// Measuring on demand (common/lesson/render.h): a frame nobody measures counts nothing and looks the same; a
// measured one counts exactly, whether it is read back at once (renders, tests, benches) or later, without
// waiting (the window's sampled frames).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>

#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;

namespace {

// The lecture's sphere is convex and its back faces are culled: every covered pixel is shaded exactly once.
TEST(Measuring, CountsEveryFragmentOfTheSphereExactly) {
  const Render r = renderStep("10.1", {"object=sphere"}, 120, 90);
  size_t covered = 0;
  for (size_t k = 0; k < r.pixels(); ++k) covered += r.covered(k);
  ASSERT_GT(covered, r.pixels() / 4) << "the sphere must fill a good part of the frame";
  EXPECT_EQ(r.counters().events("fragments"), covered);
}

TEST(Measuring, UnmeasuredFrameCountsNothingAndLooksTheSame) {
  PreparedStep s = prepare("10.1", {"a=1"});  // a = 1 flips normals: the counters have something to count
  Headless::get();                            // the GL context, before any GL object
  Renderer renderer;
  gl::Framebuffer fb(96, 72);
  const FrameStats measured = renderer.drawFrame(*s.step, s.params, fb, Measure::Now);
  const auto measuredColour = fb.readColor();
  ASSERT_TRUE(measured.measured);
  EXPECT_GT(measured.measured->counters.events("flipped"), 0u);
  const FrameStats plain = renderer.drawFrame(*s.step, s.params, fb, Measure::None);
  EXPECT_FALSE(plain.measured);
  EXPECT_FALSE(renderer.measurementPending());
  EXPECT_FALSE(renderer.poll());
  EXPECT_EQ(fb.readColor(), measuredColour);
}

TEST(Measuring, SampledMeasurementEqualsTheExactOne) {
  for (const char* step : {"10.1", "10.2", "10.3", "10.4", "10.5", "10.6"}) {
    SCOPED_TRACE(step);
    PreparedStep s = prepare(step, {});
    Headless::get();  // the GL context, before any GL object
    Renderer renderer;
    gl::Framebuffer fb(80, 60);
    const Measured exact = renderer.drawFrame(*s.step, s.params, fb, Measure::Now).measured.value().counters;
    renderer.drawFrame(*s.step, s.params, fb, Measure::Later);
    EXPECT_TRUE(renderer.measurementPending());
    std::optional<Measurement> later;
    for (int k = 0; k < 1000 && !later; ++k) {  // poll() never waits: finish the frame, then it is ready
      glFinish();
      later = renderer.poll();
    }
    ASSERT_TRUE(later);
    EXPECT_EQ(later->counters.raw(), exact.raw());
    EXPECT_TRUE(later->counters.taken());
    EXPECT_GT(exact.events("fragments"), 0u);
    EXPECT_FALSE(renderer.measurementPending());
  }
}

// The panel's "GPU ms" is the frame's: on llvmpipe a GL_TIME_ELAPSED query spans one tile (0.01 ms of a
// 10 ms frame), so GpuTimer times the frame there by the clock. A measured frame does at least the work of
// the same frame unmeasured, whose time is taken here by the clock around glFinish, the best of three; and
// the GPU cannot take longer than the call that submitted the frame and waited for it (a timer that counted
// the program builds of the frame before, 99 ms for a 5 ms frame, fails that).
TEST(Measuring, GpuTimeIsTheTimeOfTheWholeFrame) {
  PreparedStep s = prepare("10.6", {});
  Headless::get();  // the GL context, before any GL object
  Renderer renderer;
  gl::Framebuffer fb(640, 480);
  renderer.drawFrame(*s.step, s.params, fb, Measure::None);  // programs compiled, maps read
  glFinish();
  double plainMs = 1e9;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.drawFrame(*s.step, s.params, fb, Measure::None);
    glFinish();
    plainMs = std::min(plainMs, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  renderer.drawFrame(*s.step, s.params, fb, Measure::Now);  // its measured programs compiled
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  const double gpuMs = renderer.drawFrame(*s.step, s.params, fb, Measure::Now).measured.value().gpuMs;
  glFinish();
  const double callMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(gpuMs, 0.5 * plainMs) << "the measured frame's GPU time against the clock's time of the plain frame";
  EXPECT_LE(gpuMs, callMs) << "the GPU time spans more than the frame's own call";
}

// The first frame of a step builds its meshes and programs and reads its maps: its measurement says so (the
// window measures again then); the next frame's does not.
TEST(Measuring, AMeasuredFrameSaysWhetherItBuiltWhatItDrew) {
  PreparedStep s = prepare("10.3", {});
  Headless::get();  // the GL context, before any GL object
  Renderer renderer;
  gl::Framebuffer fb(64, 48);
  EXPECT_TRUE(renderer.drawFrame(*s.step, s.params, fb, Measure::Now).measured.value().built);
  EXPECT_FALSE(renderer.drawFrame(*s.step, s.params, fb, Measure::Now).measured.value().built);
  renderer.drawFrame(*s.step, s.params, fb, Measure::Later);
  glFinish();
  const std::optional<Measurement> later = renderer.poll();
  ASSERT_TRUE(later);
  EXPECT_FALSE(later->built);
  s.params.set("prec", "12");  // a sphere of another resolution: a new mesh
  EXPECT_TRUE(renderer.drawFrame(*s.step, s.params, fb, Measure::Now).measured.value().built);
}

TEST(Measuring, CountersAreDeclaredOnceAndNumberedByTheFramework) {
  const std::vector<CounterDecl> decls = {{"a", CounterDecl::Events, ""}, {"b", CounterDecl::Sum, ""},
                                          {"c", CounterDecl::Max, ""}};
  EXPECT_EQ(Measured::slots(decls), (std::vector<size_t>{0, 1, 3}));  // a sum takes two slots
  Counters raw{};
  raw[0] = 7, raw[1] = 1u << 31, raw[2] = 3;  // 3 + 2^31·2^-32 = 3.5
  const float largest = 2.25f;
  std::memcpy(&raw[3], &largest, sizeof largest);
  const Measured m(decls, raw, {});
  EXPECT_EQ(m.events("a"), 7u);
  EXPECT_DOUBLE_EQ(m.sum("b"), 3.5);
  EXPECT_DOUBLE_EQ(m.max("c"), 2.25);
  EXPECT_DOUBLE_EQ(m.mean("b", "a"), 0.5);
  EXPECT_THROW(m.events("b"), std::logic_error);  // a name of another kind
  std::vector<CounterDecl> tooMany(kCounterSlots / 2 + 1, {"s", CounterDecl::Sum, ""});
  EXPECT_THROW(Measured::slots(tooMany), std::logic_error);
  EXPECT_EQ(Measured().events("anything"), 0u) << "no measured frame reads 0";
  for (const auto& f : steps()) Measured::slots(f()->counters());  // every step's fit
}

}  // namespace
