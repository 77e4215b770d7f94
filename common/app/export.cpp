// `cglab export MANIFEST -o DIR`: every figure a TOML manifest names, rendered headless.
//   [[figure]]
//   id = "bump_torus"          # DIR/bump_torus.png
//   step = "10.1"
//   size = "640x480"           # optional, default 640x480
//   set = { a = 0.25, object = "torus", light_pos = [5, 2, 2] }
//   aov = ["normal"]           # optional, DIR/bump_torus.normal.exr
// A bad entry names its id and line; a figure that fails does not stop the others.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <toml++/toml.h>

#include "common/app/cli.h"
#include "common/app/headless.h"

namespace cglab {

namespace {

std::string where(const std::string& manifest, const toml::node& n) {
  return manifest + ":" + std::to_string(n.source().begin.line);
}

// A TOML value as the text `--set` takes: numbers and strings as written, arrays as "x,y,z".
std::string valueText(const toml::node& v, const std::string& at) {
  if (auto s = v.as_string()) return s->get();
  if (auto i = v.as_integer()) return std::to_string(i->get());
  if (auto f = v.as_floating_point()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", f->get());
    return buf;
  }
  if (auto b = v.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = v.as_array()) {
    std::string s;
    for (const auto& e : *a) s += (s.empty() ? "" : ",") + valueText(e, at);
    return s;
  }
  throw InputError(at + ": a parameter value must be a number, string, boolean or array");
}

RenderJob jobOf(const toml::table& fig, const std::string& at, const std::string& dir) {
  RenderJob job;
  const auto id = fig["id"].value<std::string>();
  const auto step = fig["step"].value<std::string>();
  if (!id || id->empty()) throw InputError(at + ": figure has no id; add id = \"name\"");
  if (!step) throw InputError(at + ": figure '" + *id + "' has no step; add step = \"10.1\"");
  job.step = *step;
  if (auto size = fig["size"].value<std::string>()) parseSize(*size, job.width, job.height);
  if (auto set = fig["set"].as_table())
    for (const auto& [k, v] : *set) job.sets.push_back(std::string(k.str()) + "=" + valueText(v, at));
  if (auto aov = fig["aov"].as_array())
    for (const auto& a : *aov) job.aovs.push_back(valueText(a, at));
  job.out = (std::filesystem::path(dir) / *id).string();
  prepare(job.step, job.sets);  // unknown step or parameter: the entry fails before rendering
  return job;
}

}  // namespace

int runExport(const std::string& manifest, const std::string& dir) {
  toml::table doc;
  try {
    doc = toml::parse_file(manifest);
  } catch (const toml::parse_error& e) {
    throw InputError(manifest + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const toml::array* figures = doc["figure"].as_array();
  if (!figures || figures->empty()) throw InputError(manifest + ": no [[figure]] entries");
  std::filesystem::create_directories(dir);
  int failed = 0, k = 0;
  for (const auto& node : *figures) {
    ++k;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string at = where(manifest, node);
    const std::string id = node.as_table() ? (*node.as_table())["id"].value_or(std::string("?")) : "?";
    std::printf("[%d/%zu] %-28s ", k, figures->size(), id.c_str());
    std::fflush(stdout);
    try {
      if (!node.as_table()) throw InputError(at + ": [[figure]] must be a table");
      render(jobOf(*node.as_table(), at, dir));
      std::printf("ok  %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } catch (const std::exception& e) {
      ++failed;
      std::printf("FAILED\n");
      std::fprintf(stderr, "cglab: figure '%s' (%s): %s\n", id.c_str(), at.c_str(), e.what());
    }
  }
  std::printf("%d of %zu figures written to %s\n", int(figures->size()) - failed, figures->size(), dir.c_str());
  return failed ? 2 : 0;
}

}  // namespace cglab
