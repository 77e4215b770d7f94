// `cglab bench export`: the time to export every figure of slides/figures.toml at its manifest size, per
// figure and in all (goal: under 60 s on the 2-core machine without a GPU).
#include <cstdio>
#include <filesystem>
#include "common/commands/cli.h"
#include "common/commands/figure.h"
#include "common/commands/headless.h"
#include "common/bench/bench.h"
#include "common/os/process.h"

namespace cglab {
namespace {

using namespace bench;

void benchExport(double) {
  const std::string manifest = CGLAB_SOURCE_DIR "/slides/figures.toml";
  const auto dir = std::filesystem::temp_directory_path() / ("cglab-bench-export-" + std::to_string(processId()));
  std::filesystem::create_directories(dir);
  std::printf("\n== export: every figure of slides/figures.toml at its manifest size ==\n");
  std::printf("%-40s %11s %10s %8s\n", "figure", "size", "ms", "panels");
  double total = 0;
  nlohmann::json series = nlohmann::json::array();
  for (const auto& f : readManifest(manifest)) {
    const auto t0 = Clock::now();
    renderFigure(f, (dir / f.id).string());
    const double ms = msSince(t0);
    total += ms;
    std::printf("%-40s %5dx%-5d %10.1f %8zu\n", f.id.c_str(), f.width, f.height, ms, std::max<size_t>(f.panels.size(), 1));
    series.push_back({{"id", f.id}, {"ms", ms}});
  }
  std::printf("%-40s %11s %10.1f   goal: under 60000 ms: %s\n", "all figures", "", total, total < 60000 ? "met" : "missed");
  record("export_ms", series);
  std::filesystem::remove_all(dir);
}

}  // namespace

CGLAB_BENCH("export", benchExport);

}  // namespace cglab
