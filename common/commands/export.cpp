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
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <type_traits>

#include <toml++/toml.h>

#include "common/commands/cli.h"
#include "common/commands/figure.h"
#include "common/commands/headless.h"
#include "common/i18n/text.h"
#include "common/lesson/toml_text.h"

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
  throw InputError(trf("%s: a parameter value must be a number, string, boolean or array", at.c_str()));
}

// A key's value when it has type T, nothing when the key is absent; any other type is an error naming its line
// (a wrong type never falls back to the default). T = double takes integers too (dt = 1).
template <class T>
std::optional<T> typed(const toml::table& t, const char* key, const char* give, const std::string& manifest) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  const std::optional<T> v = std::is_same_v<T, double> ? n->value<T>() : n->value_exact<T>();
  if (!v) throw InputError(trf("%s: %s must be %s", lineOf(manifest, *n).c_str(), key, tr(give).c_str()));
  return v;
}

// Every key of `t` must be one of `known`: a misspelt key is an error, not a silently ignored line.
void onlyKeys(const toml::table& t, const std::vector<std::string>& known, const char* where, const std::string& manifest) {
  for (const auto& [k, v] : t)
    if (std::find(known.begin(), known.end(), std::string(k.str())) == known.end()) {
      std::string list;
      for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
      throw InputError(trf("%s: unknown key '%s' in %s; keys: %s", lineOf(manifest, v).c_str(), std::string(k.str()).c_str(),
                           where, list.c_str()));
    }
}

// The `set` table as --set assignments, each checked against the step so an error names its own line.
std::vector<std::string> setsOf(const toml::table& t, const std::string& step, const std::string& manifest) {
  std::vector<std::string> sets;
  const toml::node* node = t.get("set");
  if (!node) return sets;
  const toml::table* set = node->as_table();
  if (!set) throw InputError(trf("%s: set must be a table, e.g. set = { a = 0.5 }", lineOf(manifest, *node).c_str()));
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
  onlyKeys(t, {"id", "step", "size", "supersample", "set", "aov", "frames", "dt", "layout", "panel"}, "[[figure]]", manifest);
  f.id = typed<std::string>(t, "id", "a string, e.g. id = \"bump_torus\"", manifest).value_or("");
  if (f.id.empty()) throw InputError(trf("%s: figure has no id; add id = \"name\"", at.c_str()));
  const auto step = typed<std::string>(t, "step", "a string, e.g. step = \"10.1\"", manifest);
  if (!step) throw InputError(trf("%s: figure '%s' has no step; add step = \"10.1\"", at.c_str(), f.id.c_str()));
  try {
    f.step = makeStep(*step)->info().id;
  } catch (const InputError& e) {
    throw InputError(lineOf(manifest, *t.get("step")) + ": " + e.what());
  }
  if (auto size = typed<std::string>(t, "size", "a string WIDTHxHEIGHT, e.g. size = \"640x480\"", manifest)) {
    try {
      parseSize(*size, f.width, f.height);
    } catch (const InputError& e) {
      throw InputError(lineOf(manifest, *t.get("size")) + ": " + e.what());
    }
  }
  // range errors of these are validateFigure's, named at the entry's line
  f.supersample = int(std::clamp<int64_t>(typed<int64_t>(t, "supersample", "an integer 1..8", manifest).value_or(1), -1, 1000));
  f.frames = int(std::clamp<int64_t>(typed<int64_t>(t, "frames", "an integer, the frames of the sequence", manifest).value_or(0), -1,
                                     kMaxFigureFrames + 1));
  f.dt = typed<double>(t, "dt", "a number of seconds, e.g. dt = 0.04", manifest).value_or(1.0 / 30);
  f.layout = typed<std::string>(t, "layout", "a string: side_by_side or split", manifest).value_or("side_by_side");
  f.sets = setsOf(t, f.step, manifest);
  if (const toml::node* aov = t.get("aov")) {
    if (!aov->as_array())
      throw InputError(trf("%s: aov must be an array of names, e.g. aov = [\"normal\"]", lineOf(manifest, *aov).c_str()));
    for (const auto& a : *aov->as_array()) {
      if (!a.as_string()) throw InputError(trf("%s: an aov is a name in quotes, e.g. \"normal\"", lineOf(manifest, a).c_str()));
      f.aovs.push_back(a.as_string()->get());
    }
  }
  if (const toml::node* panels = t.get("panel")) {
    if (!panels->as_array()) throw InputError(trf("%s: panels are [[figure.panel]] tables", lineOf(manifest, *panels).c_str()));
    for (const auto& node : *panels->as_array()) {
      const toml::table* p = node.as_table();
      if (!p) throw InputError(trf("%s: [[figure.panel]] must be a table", lineOf(manifest, node).c_str()));
      onlyKeys(*p, {"caption", "set"}, "[[figure.panel]]", manifest);
      f.panels.push_back({typed<std::string>(*p, "caption", "a string", manifest).value_or(""), setsOf(*p, f.step, manifest)});
    }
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
  std::ifstream in(manifest, std::ios::binary);
  if (!in) throw InputError(trf("manifest '%s' cannot be read; check the path", manifest.c_str()));
  return readManifestText(std::string(std::istreambuf_iterator<char>(in), {}), manifest, errors);
}

std::vector<FigureSpec> readManifestText(const std::string& text, const std::string& manifest,
                                         std::vector<std::string>* errors) {
  const toml::table doc = parseTomlText(text, manifest);
  const toml::array* figures = doc["figure"].as_array();
  if (!figures || figures->empty()) throw InputError(trf("%s: no [[figure]] entries", manifest.c_str()));
  std::vector<FigureSpec> specs;
  std::map<std::string, std::string> firstLine;  // id -> where it was first defined
  for (const auto& node : *figures) {
    try {
      if (!node.as_table()) throw InputError(trf("%s: [[figure]] must be a table", lineOf(manifest, node).c_str()));
      FigureSpec f = figureOf(*node.as_table(), manifest);
      const auto [it, fresh] = firstLine.emplace(f.id, lineOf(manifest, node));
      if (!fresh)
        throw InputError(trf("%s: duplicate id '%s' (first at %s): each figure writes DIR/ID.png, so give each its own id",
                             lineOf(manifest, node).c_str(), f.id.c_str(), it->second.c_str()));
      specs.push_back(std::move(f));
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
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%s\n", trf("ok  %.2f s", seconds).c_str());
    } catch (const std::exception& e) {
      ++failed;
      std::printf("%s\n", tr("FAILED").c_str());
      std::fprintf(stderr, "cglab: %s\n", trf("figure '%s': %s", f.id.c_str(), e.what()).c_str());
    }
    std::fflush(stdout);
  }
  std::printf("%s\n", trf("%d of %zu figures written to %s in %.1f s", int(figures.size() + errors.size()) - failed,
                           figures.size() + errors.size(), dir.c_str(),
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count())
                           .c_str());
  return failed ? 2 : 0;
}

}  // namespace cglab
