// `cglab bench web`: the browser's site (docs/web.md) in Debian's headless Chromium, WebGL2 drawn by SwiftShader:
// its size (goal: under 25 MB, assets included), the time to its first frame on localhost with a cold cache
// (goal: under 5 s), and each step's frame against tools/bare_webgl.html, a bare WebGL2 page in plain
// JavaScript that shares no code with CG Lab and draws 10.1's torus with the lecture's shaders, at the same
// canvas size in the same browser in the same run (goal: 10.1 at most 1.5x that page, every step at most 4x).
// A frame is timed as drawn and waited for (a one-pixel read: Chromium's glFinish does not wait), the median
// of 60 frames after 10, on both pages alike.
#include <cstdio>
#include <filesystem>

#include "common/bench/bench.h"
#include "common/commands/static_server.h"
#include "common/commands/web_cmd.h"
#include "common/commands/webdriver.h"
#include "common/i18n/text.h"
#include "common/lesson/step.h"
#include "common/os/environment.h"
#include "common/os/temp_dir.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using namespace bench;

constexpr int kFrames = 60, kWarm = 10, kRounds = 3;
const std::string kSize = std::to_string(kWidth) + "x" + std::to_string(kHeight);

double stepFrameMs(Browser& b, const StaticServer& server, const std::string& step) {
  b.open(server.url() + "index.html?size=" + kSize + "#" + step);
  if (!b.waitFor("window.Module && Module.cglabFirstFrame"))
    throw std::runtime_error(trf("bench web: step %s drew no frame in the browser", step.c_str()));
  b.run("Module._cglab_frames(" + std::to_string(kWarm) + ");");
  return b.run("return Module._cglab_frames(" + std::to_string(kFrames) + ");").get<double>();
}

double bareFrameMs(Browser& b, const StaticServer& server) {
  b.open(server.url() + "bare_webgl.html?size=" + kSize);
  if (!b.waitFor("window.bareReady || window.bareError") || !b.run("return window.bareError || '';").get<std::string>().empty())
    throw std::runtime_error(tr("bench web: the bare WebGL2 page (tools/bare_webgl.html) drew nothing"));
  b.run("bareFrames(" + std::to_string(kWarm) + ");");
  return b.run("return bareFrames(" + std::to_string(kFrames) + ");").get<double>();
}

void benchWeb(double) {
  const fs::path work = makeTempDir("cglab-bench-web");
  const std::string site = (work / "site").string();
  buildSite(site);
  long long total = 0;
  std::printf("\n== web: the site `cglab web` writes ==\n%-24s %12s\n", "file", "bytes");
  for (const auto& [name, bytes] : siteFiles(site)) std::printf("%-24s %12lld\n", name.c_str(), bytes), total += bytes;
  std::printf("%-24s %12lld   %.1f MB; goal: under 25 MB: %s\n", "all", total, double(total) / 1e6, total < 25e6 ? "met" : "missed");
  fs::copy_file(CGLAB_SOURCE_DIR "/tools/bare_webgl.html", fs::path(site) / "bare_webgl.html");
  StaticServer server(site);
  server.start();

  // a fresh browser each time: its own new profile, so nothing is cached
  std::vector<double> first;
  for (int k = 0; k < kRounds; ++k) {
    Browser b({kWidth, kHeight});
    b.open(server.url() + "index.html?size=" + kSize + "#10.1");
    if (!b.waitFor("window.Module && Module.cglabFirstFrame")) throw std::runtime_error(tr("bench web: the page drew no frame"));
    first.push_back(b.run("return Module.cglabFirstFrame;").get<double>());
  }
  std::printf("\n== web: time to the first frame of #10.1 on localhost, cold cache (from navigation) ==\n");
  std::printf("median %.0f ms, worst %.0f ms over %d fresh browsers; goal: under 5000 ms: %s\n", quantile(first, 0.5),
              quantile(first, 1.0), kRounds, quantile(first, 0.5) < 5000 ? "met" : "missed");

  // rounds alternate the bare page and the steps: the machine's speed drifts over minutes
  Browser b({kWidth, kHeight});
  std::vector<double> bare;
  std::map<std::string, std::vector<double>> steps;
  for (int round = 0; round < kRounds; ++round) {
    bare.push_back(bareFrameMs(b, server));
    for (const auto& make : cglab::steps()) {
      const std::string id = make()->info().id;
      steps[id].push_back(stepFrameMs(b, server, id));
    }
  }
  const double bareMs = quantile(bare, 0.5);
  std::printf("\n== web: each step's frame at %s in headless Chromium (SwiftShader) against the bare WebGL2 page ==\n",
              kSize.c_str());
  std::printf("%-28s %10s %8s %8s\n", "page", "ms/frame", "x bare", "goal");
  std::printf("%-28s %10.2f %8.2f\n", "tools/bare_webgl.html", bareMs, 1.0);
  nlohmann::json series;
  for (const auto& [id, ms] : steps) {
    const double m = quantile(ms, 0.5), goal = id == "10.1" ? 1.5 : 4.0;
    std::printf("%-28s %10.2f %8.2f %6.1fx %s\n", ("#" + id).c_str(), m, m / bareMs, goal, m / bareMs <= goal ? "met" : "missed");
    series[id] = m;
  }
  series["bare"] = bareMs;
  record("web_frame_ms", series);
  record("web_first_frame_ms", quantile(first, 0.5));
  record("web_site_bytes", total);
  fs::remove_all(work);
}

}  // namespace

CGLAB_BENCH("web", benchWeb);

}  // namespace cglab
