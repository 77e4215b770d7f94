// `cglab export MANIFEST -o DIR`: every figure a TOML manifest names, rendered headless:
//   [[figure]]
//   id = "bump_torus"               # DIR/bump_torus.png
//   step = "10.1"
//   size = "640x480"                # of each panel; default 640x480
//   supersample = 2                 # optional: rendered 2× larger and box-filtered down
//   set = { a = 0.25, light_pos = [5, 2, 2] }
//   aov = ["normal"]                # optional: DIR/bump_torus.normal.exr (single renders)
//   frames = 30                     # optional: a sequence, the step's time advancing by dt
//   layout = "side_by_side"         # with panels: or "split" (two panels in one frame)
//   [[figure.panel]]
//   caption = "..."
//   set = { a = 1.0 }
// A bad entry names the manifest line and what to fix; a figure that fails does not stop the others.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <toml++/toml.h>

#include "common/app/cli.h"
#include "common/app/figure.h"
#include "common/app/headless.h"

namespace cglab {

namespace {

std::string lineOf(const std::string& manifest, const toml::node& n) {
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

// The `set` table as --set assignments, each checked against the step so an error names its own line.
std::vector<std::string> setsOf(const toml::table& t, const std::string& step, const std::string& manifest) {
  std::vector<std::string> sets;
  const toml::table* set = t["set"].as_table();
  if (!set) return sets;
  const PreparedStep s = prepare(step, {});
  ParamSet check = s.params;
  for (const auto& [k, v] : *set) {
    const std::string at = lineOf(manifest, v);
    const std::string assignment = std::string(k.str()) + "=" + valueText(v, at);
    try {
      check.set(assignment);
    } catch (const InputError& e) {
      throw InputError(at + ": " + e.what());
    }
    sets.push_back(assignment);
  }
  return sets;
}

FigureSpec figureOf(const toml::table& t, const std::string& manifest) {
  FigureSpec f;
  const std::string at = lineOf(manifest, t);
  f.id = t["id"].value_or(std::string());
  if (f.id.empty()) throw InputError(at + ": figure has no id; add id = \"name\"");
  const auto step = t["step"].value<std::string>();
  if (!step) throw InputError(at + ": figure '" + f.id + "' has no step; add step = \"10.1\"");
  try {
    f.step = makeStep(*step)->info().id;
  } catch (const InputError& e) {
    throw InputError(lineOf(manifest, *t.get("step")) + ": " + e.what());
  }
  if (auto size = t["size"].value<std::string>()) {
    try {
      parseSize(*size, f.width, f.height);
    } catch (const InputError& e) {
      throw InputError(lineOf(manifest, *t.get("size")) + ": " + e.what());
    }
  }
  f.supersample = int(t["supersample"].value_or(int64_t(1)));
  f.frames = int(t["frames"].value_or(int64_t(0)));
  f.dt = t["dt"].value_or(1.0 / 30);
  f.layout = t["layout"].value_or(std::string("side_by_side"));
  f.sets = setsOf(t, f.step, manifest);
  if (auto aov = t["aov"].as_array())
    for (const auto& a : *aov) f.aovs.push_back(valueText(a, lineOf(manifest, a)));
  if (auto panels = t["panel"].as_array())
    for (const auto& node : *panels) {
      const toml::table* p = node.as_table();
      if (!p) throw InputError(lineOf(manifest, node) + ": [[figure.panel]] must be a table");
      f.panels.push_back({p->get("caption") ? (*p)["caption"].value_or(std::string()) : "", setsOf(*p, f.step, manifest)});
    }
  try {
    validateFigure(f);
  } catch (const InputError& e) {
    throw InputError(at + ": " + e.what());
  }
  return f;
}

}  // namespace

std::vector<FigureSpec> readManifest(const std::string& manifest, std::vector<std::string>* errors) {
  toml::table doc;
  try {
    doc = toml::parse_file(manifest);
  } catch (const toml::parse_error& e) {
    throw InputError(manifest + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const toml::array* figures = doc["figure"].as_array();
  if (!figures || figures->empty()) throw InputError(manifest + ": no [[figure]] entries");
  std::vector<FigureSpec> specs;
  for (const auto& node : *figures) {
    try {
      if (!node.as_table()) throw InputError(lineOf(manifest, node) + ": [[figure]] must be a table");
      specs.push_back(figureOf(*node.as_table(), manifest));
    } catch (const InputError& e) {
      if (!errors) throw;
      errors->push_back(e.what());
    }
  }
  return specs;
}

int runExport(const std::string& manifest, const std::string& dir) {
  std::vector<std::string> errors;
  const std::vector<FigureSpec> figures = readManifest(manifest, &errors);
  for (const auto& e : errors) std::fprintf(stderr, "cglab: %s\n", e.c_str());
  std::filesystem::create_directories(dir);
  int failed = int(errors.size()), k = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& f : figures) {
    const auto t0 = std::chrono::steady_clock::now();
    std::printf("[%d/%zu] %-40s ", ++k, figures.size(), f.id.c_str());
    std::fflush(stdout);
    try {
      renderFigure(f, (std::filesystem::path(dir) / f.id).string());
      std::printf("ok  %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } catch (const std::exception& e) {
      ++failed;
      std::printf("FAILED\n");
      std::fprintf(stderr, "cglab: figure '%s': %s\n", f.id.c_str(), e.what());
    }
    std::fflush(stdout);
  }
  std::printf("%d of %zu figures written to %s in %.1f s\n", int(figures.size() + errors.size()) - failed,
              figures.size() + errors.size(), dir.c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return failed ? 2 : 0;
}

}  // namespace cglab
