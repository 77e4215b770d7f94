// `cglab bench speed`: what a student's frame costs, per step, against a baseline that shares no code with
// CG Lab (tools/bare_loop.cpp: the first step's scene drawn as the textbook's programs draw it).
//   headless: the step's default frame at 1280x720 through the Renderer, nothing measured, each frame
//             submitted and finished (glFinish), in this process;
//   window:   `cglab run STEP --frames N --frame-log F` in a child process under Xvfb (started here when
//             there is no DISPLAY): the ms between consecutive swaps of the whole 1280x720 window, panel and
//             presentation included, the scene being the 900x720 left of the panel.
// Goals: the first step at most 1.10x the bare loop headless and 1.5x in the window (measured again in
// alternating rounds, alternatingRatios); every step in the window at most 4x the bare loop (60 fps here).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/commands/headless.h"
#include "common/bench/bench.h"
#include "common/i18n/text.h"
#include "common/os/process.h"

namespace cglab {
namespace {

using namespace bench;
namespace fs = std::filesystem;

constexpr int kFrames = 120, kWindowFrames = 150, kWindowSkip = 20;  // the window's first frames compile and settle

struct Row {
  std::string name;
  double median = 0, p90 = 0;
};

std::string tempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("cglab-speed-" + std::to_string(processId()) + "-" + name)).string();
}

// The commands a window needs in front: none with a display, else a private Xvfb screen of the window's size.
std::vector<std::string> displayPrefix() {
  const char* d = std::getenv("DISPLAY");
  if (d && *d) return {};
  return {"xvfb-run", "-a", "-s", "-screen 0 1280x720x24"};
}

// The bare loop's "ms/frame median p90: M P" line.
Row bareLoop(const std::string& mode) {
  std::vector<std::string> argv = mode == "window" ? displayPrefix() : std::vector<std::string>{};
  argv.insert(argv.end(), {CGLAB_BUILD_DIR "/cglab-bare-loop", mode, "1280x720", std::to_string(kWindowFrames)});
  const std::string out = tempPath("bare.txt");
  // The baseline draws as the textbook's programs do, on the machine's own GL 4.5, whatever tier --gl asked
  // of the steps: where Mesa stands in for GL 4.1 or ES 3.0 (its overrides, docs/architecture.md "GL
  // tiers"), the bare loop runs without them, so each tier's frame is held to the same baseline.
  const std::vector<std::string> nativeGl = {"MESA_GL_VERSION_OVERRIDE", "MESA_GLSL_VERSION_OVERRIDE",
                                             "MESA_EXTENSION_OVERRIDE", "MESA_GLES_VERSION_OVERRIDE"};
  if (!runProcess({.argv = argv, .env = nativeGl, .stdoutFile = out}).succeeded())
    throw std::runtime_error(trf("bench speed: cglab-bare-loop %s failed", mode.c_str()));
  Row r{"bare loop (" + mode + ")"};
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  fs::remove(out);
  if (std::sscanf(line.c_str(), "ms/frame median p90: %lf %lf", &r.median, &r.p90) != 2)
    throw std::runtime_error(trf("bench speed: cglab-bare-loop printed '%s'", line.c_str()));
  return r;
}

Row headless(const StepInfo& info) {
  Headless& h = Headless::get();
  gl::Framebuffer fb(kWidth, kHeight);
  PreparedStep s = prepare(info.id, {});
  Timing t;
  timeFinished(kFrames, t, [&] { h.draw(*s.step, s.params, fb); });
  return {info.id, t.wall(), t.wall(0.9)};
}

Row window(const StepInfo& info) {
  std::vector<std::string> argv = displayPrefix();
  const std::string times = tempPath("frames.json");
  argv.insert(argv.end(), {CGLAB_BUILD_DIR "/cglab", "run", info.id, "--frames", std::to_string(kWindowFrames),
                           "--frame-log", times});
  if (!runProcess({.argv = argv, .stdoutFile = "/dev/null"}).succeeded())
    throw std::runtime_error(trf("bench speed: `cglab run %s` failed", info.id.c_str()));
  std::vector<double> ms;
  for (const auto& frame : nlohmann::json::parse(std::ifstream(times)))
    if (frame["ms"].is_number()) ms.push_back(frame["ms"].get<double>());
  fs::remove(times);
  if (ms.size() <= size_t(kWindowSkip)) throw std::runtime_error(tr("bench speed: the window drew too few frames"));
  ms.erase(ms.begin(), ms.begin() + kWindowSkip);
  return {info.id, quantile(ms, 0.5), quantile(ms, 0.9)};
}

// The first step's two ratios, measured in alternating rounds: the bare loop, then the step headless and in
// the window, five times. A ratio is taken within its round, so drift between rounds (tens of percent over
// minutes here) does not enter it; the goals are judged on the median round.
constexpr int kRounds = 5;
struct Ratios {
  std::vector<double> headless, window;
};
Ratios alternatingRatios(const StepInfo& info) {
  Ratios r;
  for (int k = 0; k < kRounds; ++k) {
    const double bare = bareLoop("headless").median;
    r.headless.push_back(headless(info).median / bare);
    r.window.push_back(window(info).median / bare);
  }
  return r;
}
std::string spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  char text[96];
  std::snprintf(text, sizeof text, "%.2fx (median of %zu rounds, %.2f-%.2f)", quantile(v, 0.5), v.size(), v.front(),
                v.back());
  return text;
}

void benchSpeed(double) {
  std::printf("\n== speed: each step's default frame at %dx%d against the bare loop (tools/bare_loop.cpp) ==\n",
              kWidth, kHeight);
  // the bare loop before and after the steps: this machine's speed drifts by tens of percent over minutes,
  // and the ratios are to the mean of the two
  const Row bareBefore = bareLoop("headless"), bareWindow = bareLoop("window");
  std::vector<std::pair<Row, Row>> rows;  // headless, window
  for (size_t k = 0; k < steps().size(); ++k) {
    const StepInfo info = steps()[k]()->info();
    rows.push_back({headless(info), window(info)});
  }
  const Row bareAfter = bareLoop("headless");
  const Row bareHeadless{"bare loop", (bareBefore.median + bareAfter.median) / 2, (bareBefore.p90 + bareAfter.p90) / 2};
  std::printf("%-22s %9s %9s %8s %9s %9s %8s %8s\n", "step", "headless", "p90", "x bare", "window", "p90", "x bare",
              "fps");
  std::printf("%-22s %9.2f %9.2f %8s %9.2f %9.2f %8s %8.1f   (headless %.2f before the steps, %.2f after)\n",
              "bare loop", bareHeadless.median, bareHeadless.p90, "1.00", bareWindow.median, bareWindow.p90, "",
              1000 / bareWindow.median, bareBefore.median, bareAfter.median);
  nlohmann::json series = nlohmann::json::array();
  std::vector<std::string> goals;
  for (size_t k = 0; k < steps().size(); ++k) {
    const StepInfo info = steps()[k]()->info();
    const Row &hl = rows[k].first, &win = rows[k].second;
    const double xh = hl.median / bareHeadless.median, xw = win.median / bareHeadless.median;
    std::printf("%-22s %9.2f %9.2f %8.2f %9.2f %9.2f %8.2f %8.1f\n", (info.id + " " + info.slug).substr(0, 22).c_str(),
                hl.median, hl.p90, xh, win.median, win.p90, xw, 1000 / win.median);
    std::fflush(stdout);
    series.push_back({{"step", info.id}, {"headless_ms", hl.median}, {"window_ms", win.median},
                      {"bare_headless_ms", bareHeadless.median}});
    char line[160];
    if (k == 0) {
      const Ratios r = alternatingRatios(info);
      std::snprintf(line, sizeof line, "%s headless %s the bare loop (goal 1.10x): %s", info.id.c_str(),
                    spread(r.headless).c_str(), quantile(r.headless, 0.5) <= 1.10 ? "met" : "missed");
      goals.push_back(line);
      std::snprintf(line, sizeof line, "%s window %s the bare loop (goal 1.5x): %s", info.id.c_str(),
                    spread(r.window).c_str(), quantile(r.window, 0.5) <= 1.5 ? "met" : "missed");
      goals.push_back(line);
    }
    std::snprintf(line, sizeof line, "%s window %.2fx the bare loop, %.0f fps (goal 4x, 60 fps): %s", info.id.c_str(),
                  xw, 1000 / win.median, xw <= 4 && 1000 / win.median >= 60 ? "met" : "missed");
    goals.push_back(line);
  }
  std::printf("ms per frame, median and 90th percentile; headless: submit + glFinish, nothing measured; window:\n"
              "between consecutive swaps, panel and presentation included; x bare: / the bare headless loop\n");
  for (const auto& g : goals) std::printf("  %s\n", g.c_str());
  record("speed", series);
}

}  // namespace

CGLAB_BENCH("speed", benchSpeed);

}  // namespace cglab
