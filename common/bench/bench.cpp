#include "common/bench/bench.h"

#include <fcntl.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include "common/commands/cli.h"
#include "common/commands/headless.h"
#include "common/i18n/text.h"
#include "common/os/atomic_file.h"
#include "common/os/process.h"

namespace cglab {
namespace bench {



void timeFinished(int frames, Timing& t, const std::function<void()>& submit) {
  for (int k = -kWarmup; k < frames; ++k) {
    const auto t0 = Clock::now();
    submit();
    glFinish();
    const double wall = msSince(t0);
    if (k >= 0) t.wallMs.push_back(wall);
  }
}
void timePipelined(int frames, Timing& t, const std::function<void()>& submit) {
  const auto t0 = Clock::now();
  for (int k = 0; k < frames; ++k) submit();
  glFinish();
  t.pipelinedMs.push_back(msSince(t0) / frames);
}

double timeFreshRender(const std::string& step, bool shaderCache) {
  const std::string out = (std::filesystem::temp_directory_path() / ("cglab-bench-" + std::to_string(processId()))).string();
  const std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
  const auto t0 = Clock::now();
  // the child's "wrote ..." line would break the table
  const Finished child = runProcess({.argv = {CGLAB_BUILD_DIR "/cglab", "render", step, "--size", size, "-o", out},
                                     .env = shaderCache ? std::vector<std::string>{}
                                                        : std::vector<std::string>{"MESA_SHADER_CACHE_DISABLE=true"},
                                     .stdoutFile = "/dev/null"});
  const double ms = msSince(t0);
  std::filesystem::remove(out + ".png");
  if (!child.succeeded()) throw std::runtime_error(trf("bench: the child `cglab render %s` failed", step.c_str()));
  return ms;
}

std::map<std::string, std::function<void(double)>>& registry() {
  static std::map<std::string, std::function<void(double)>> r;
  return r;
}

std::vector<std::string>& plotted() {
  static std::vector<std::string> p;
  return p;
}

nlohmann::json& records() {
  static nlohmann::json r = nlohmann::json::object();
  return r;
}

void record(const std::string& key, nlohmann::json value) { records()[key] = std::move(value); }

bool hasBench(const std::string& name) { return registry().count(name) != 0; }

bool registerBench(const std::string& name, std::function<void(double)> fn, bool isPlotted) {
  registry()[name] = std::move(fn);
  if (isPlotted) {
    plotted().push_back(name);
    std::sort(plotted().begin(), plotted().end());
  }
  return true;
}

std::vector<std::string> plottedBenches() { return plotted(); }

}  // namespace bench

using namespace bench;

namespace {

// With --json the tables go nowhere while the benches run, so that standard output carries the JSON alone.
class TablesHidden {
 public:
  explicit TablesHidden(bool hide) {
    if (!hide) return;
    std::fflush(stdout);
    tables_ = dup(STDOUT_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    if (tables_ < 0 || null < 0 || dup2(null, STDOUT_FILENO) < 0) throw std::runtime_error(tr("bench --json: cannot set the tables aside"));
    close(null);
  }
  ~TablesHidden() {
    if (tables_ < 0) return;
    std::fflush(stdout);
    dup2(tables_, STDOUT_FILENO);
    close(tables_);
  }
  TablesHidden(const TablesHidden&) = delete;
  TablesHidden& operator=(const TablesHidden&) = delete;

 private:
  int tables_ = -1;  // the real standard output, while hidden
};

}  // namespace

int runBench(const std::vector<std::string>& names, const std::string& seriesPath, bool json) {
  std::vector<std::string> ids;  // every name is checked before any GL work
  if (!seriesPath.empty() && std::filesystem::path(seriesPath).has_parent_path() &&
      !std::filesystem::is_directory(std::filesystem::path(seriesPath).parent_path()))
    throw InputError(trf("-o %s: its folder does not exist; create it", seriesPath.c_str()));
  if (names.empty())
    for (const auto& [id, fn] : registry()) ids.push_back(id);
  for (const auto& name : names) {
    const std::string id = registry().count(name) ? name : makeStep(name)->info().id;  // InputError if unknown
    if (!registry().count(id)) {
      std::string known;
      for (const auto& [k, fn] : registry()) known += (known.empty() ? "" : ", ") + k;
      throw InputError(trf("bench: %s has no benchmark; benchmarks: %s", id.c_str(), known.c_str()));
    }
    ids.push_back(id);
  }
  std::optional<TablesHidden> hidden(std::in_place, json);
  const bool firstGlUse = !GLAD_GL_VERSION_3_0 && !GLAD_GL_ES_VERSION_3_0;  // glad loads GL with the process's first context
  const auto t0 = Clock::now();
  Headless::get();
  const double contextMs = firstGlUse ? msSince(t0) : -1;
  std::printf("GL renderer: %s\n", gl::rendererString().c_str());
  double load = 0;  // other processes on these cores inflate every time below
  if (getloadavg(&load, 1) == 1)
    std::printf("CPU load: %.2f (1-minute average) on %u cores\n", load, std::thread::hardware_concurrency());
  for (const auto& id : ids) {
    registry().at(id)(id == ids.front() ? contextMs : -1);
    std::fflush(stdout);
  }
  hidden.reset();
  if (json) std::printf("%s\n", records().dump(1).c_str());
  if (!seriesPath.empty()) {
    writeTextAtomically(seriesPath, records().dump(1) + "\n");
    std::fprintf(json ? stderr : stdout, "\n%s\n", trf("wrote %s", seriesPath.c_str()).c_str());
  }
  return 0;
}

}  // namespace cglab
