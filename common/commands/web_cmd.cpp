#include "common/commands/web_cmd.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "common/assets/assets.h"
#include "common/commands/command_line.h"
#include "common/commands/static_server.h"
#include "common/i18n/text.h"
#include "common/os/environment.h"
#include "common/os/process.h"
#include "common/params/params.h"

namespace fs = std::filesystem;

namespace cglab {

namespace {

const std::string kWebBuild = CGLAB_BUILD_DIR "/web";
const std::string kWebSources = CGLAB_BUILD_DIR "/web-sources";
// Debian's Emscripten runs its JS tools with the machine's node, which finds Debian's acorn only so
const std::vector<std::string> kEmscriptenEnv = {"NODE_PATH=/usr/share/nodejs"};

// `log`: where its output goes ("": this process's standard error)
void run(std::vector<std::string> argv, const char* what, const std::string& log = "") {
  const Finished f = runProcess({.argv = std::move(argv), .env = kEmscriptenEnv, .stdoutFile = log, .stderrFile = log,
                                 .stdoutToStderr = log.empty()});
  if (!f.succeeded() && log.empty()) throw std::runtime_error(trf("the browser build failed in %s; see the lines above", what));
  if (!f.succeeded()) throw std::runtime_error(trf("the browser build failed in %s; see %s", what, log.c_str()));
}

// cglab.js and cglab.wasm, built from the same sources as the native build (its folder lists: CMakeLists.txt)
void buildProgram() {
  if (findExecutable("emcmake").empty())
    throw InputError(tr("the browser build needs Debian's Emscripten: apt-get install emscripten (./cglab installs it)"));
  if (!fs::exists(kWebSources + "/ready"))
    throw InputError(trf("the browser build needs Debian's imgui and zlib sources in %s: run ./cglab, which fetches them "
                         "(apt-get source)", kWebSources.c_str()));
  if (!fs::exists(kWebBuild + "/CMakeCache.txt"))
    run({"emcmake", "cmake", "-S", CGLAB_SOURCE_DIR, "-B", kWebBuild, "-DCMAKE_BUILD_TYPE=Release",
         "-DCGLAB_WEB_SOURCES=" + kWebSources}, "emcmake cmake");
  run({"cmake", "--build", kWebBuild, "-j" + std::to_string(std::max(1u, std::thread::hardware_concurrency())), "--",
       "--no-print-directory"}, "cmake --build");
}

// One package of every file the runtime reads at its CGLAB_SOURCE_DIR (/cglab, cmake/web.cmake) and in its
// asset cache (/assets, common/web/main.cpp): the shaders, the manifest, the fetched assets (each checked
// against its SHA-256 on the way) and the generated ones (made here first where the cache lacks them).
void package(const fs::path& site) {
  std::vector<std::string> argv = {"python3", "/usr/share/emscripten/tools/file_packager.py", (site / "cglab.data").string(),
                                   "--preload", CGLAB_SOURCE_DIR "/shaders@/cglab/shaders",
                                   CGLAB_SOURCE_DIR "/assets/manifest@/cglab/assets/manifest"};
  std::vector<std::string> names;
  for (const Asset& a : assetManifest()) names.push_back(a.name);
  for (const std::string& g : generatedAssetNames()) names.push_back(g);
  for (const std::string& name : names) {
    const std::string file = resolveInput(name, name);
    argv.push_back(file + "@/assets/" + fs::path(file).filename().string());
  }
  argv.insert(argv.end(), {"--js-output=" + (site / "cglab-data.js").string(), "--no-node"});
  run(argv, "file_packager.py", kWebBuild + "/file_packager.log");  // its advice to the build is for emcc's own use
}

}  // namespace

std::vector<std::pair<std::string, long long>> siteFiles(const std::string& folder) {
  std::vector<std::pair<std::string, long long>> files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files.emplace_back(fs::relative(e.path(), folder).string(), (long long)e.file_size());
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return files;
}

void buildSite(const std::string& folder) {
  const fs::path out = fs::absolute(folder);
  if (fs::exists(out) && !(fs::exists(out / "index.html") && fs::exists(out / "cglab.wasm")))
    throw InputError(trf("-o '%s' exists and is not a CG Lab site; give a new folder or an earlier site", folder.c_str()));
  if (!out.parent_path().empty() && !fs::is_directory(out.parent_path()))
    throw InputError(trf("-o '%s': folder '%s' does not exist; create it first", folder.c_str(), out.parent_path().c_str()));
  buildProgram();
  // the site is made beside its folder and put in its place whole: a failed build leaves the old one as it was
  const fs::path tmp = out.string() + ".tmp-" + std::to_string(processId());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    for (const char* file : {"cglab.js", "cglab.wasm"}) fs::copy_file(kWebBuild + "/" + file, tmp / file);
    fs::copy_file(CGLAB_SOURCE_DIR "/common/web/index.html", tmp / "index.html");
    package(tmp);
    fs::remove_all(out);
    fs::rename(tmp, out);
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
  long long total = 0;
  for (const auto& [name, size] : siteFiles(out.string())) total += size;
  std::printf("%s\n", trf("wrote %s (%.1f MB)", folder.c_str(), double(total) / 1e6).c_str());
}

int runWebCmd(const std::vector<std::string>& args) {
  CLI::App app("The course in the browser: every step with its panel, a static site (docs/web.md).", "cglab web");
  describeCommand(app);
  std::string out = "web";
  bool serve = false;
  int port = 0;
  app.add_option("-o,--output", out, "the site's folder (default: web)")->type_name("DIR");
  app.add_flag("--serve", serve, "then serve it on 127.0.0.1 until Ctrl+C (the address is printed)");
  app.add_option("--port", port, "the port to serve on (default: a free one)")->type_name("N");
  if (!parseCommand(app, args)) return 0;
  if (port < 0 || port > 65535) throw InputError(trf("--port %d: give 0 (a free port) or 1..65535", port));
  buildSite(out);
  if (!serve) return 0;
  StaticServer server(out, port);
  std::printf("%s\n", trf("serving %s at %s#10.1 (Ctrl+C stops)", out.c_str(), server.url().c_str()).c_str());
  std::fflush(stdout);
  server.serve();
  return 0;
}

}  // namespace cglab
