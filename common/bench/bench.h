// The benchmark harness of `cglab bench` (docs/architecture.md, "Measuring"): timing helpers and the registry
// of benchmarks. A step's benchmark lives beside it (chapters/.../*_bench.cpp) and registers itself.
// A benchmark prints tables, headless, in the process's EGL context; it is not a test. Wall time is taken
// with std::chrono around submit + glFinish; tables give medians (and 90th percentiles) over many frames.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/measure/statistics.h"

namespace cglab::bench {

using Clock = std::chrono::steady_clock;
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr int kWidth = 1280, kHeight = 720;  // the issues' frame size for ms per frame
constexpr int kWarmup = 3;                   // frames drawn before timing starts


struct Timing {
  std::vector<double> wallMs, pipelinedMs;
  double wall(double q = 0.5) const { return quantile(wallMs, q); }
  double pipelined() const { return quantile(pipelinedMs, 0.5); }
};

// Two ways to time `frames` frames, after a warm-up:
// - finished: each frame is submit() + glFinish, timed alone (wall time; llvmpipe's GL_TIME_ELAPSED spans
//   only the last tiles a thread drew, Mesa lp_rast.c, so no GPU time is taken);
// - pipelined: submit() back to back, one glFinish at the end, ms per frame: the throughput of a loop that
//   never waits, as a window's swap loop does. Anything that waits for a frame inside submit() shows here.
void timeFinished(int frames, Timing& t, const std::function<void()>& submit);
void timePipelined(int frames, Timing& t, const std::function<void()>& submit);

// Wall time of a fresh `cglab render STEP --size WxH` from spawn to exit (the cglab binary of this build).
double timeFreshRender(const std::string& step, bool shaderCache);

// Registers the benchmark `name` (a step id such as "10.1", or a name such as "export"). `fn` receives the
// milliseconds the process's GL context took to create when it is the first benchmark run, else -1.
// `plotted`: it records the series slides/plots.py draws, so `cglab slides` runs it.
bool registerBench(const std::string& name, std::function<void(double contextMs)> fn, bool plotted = false);
bool hasBench(const std::string& name);
std::vector<std::string> plottedBenches();  // in name order

// A measured series for `cglab bench -o FILE` (the plots of slides/plots.py read it) and `--json`: key -> value.
void record(const std::string& key, nlohmann::json value);

}  // namespace cglab::bench

#define CGLAB_BENCH(name, fn) static const bool cglab_bench_registered_##fn = ::cglab::bench::registerBench(name, fn)
#define CGLAB_PLOTTED_BENCH(name, fn) \
  static const bool cglab_bench_registered_##fn = ::cglab::bench::registerBench(name, fn, true)
