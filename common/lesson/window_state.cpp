#include "common/lesson/window_state.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/lesson/toml_text.h"
#include "common/assets/assets.h"
#include "common/i18n/text.h"
#include "common/os/atomic_file.h"

namespace cglab {

std::string windowStatePath() {
  if (const char* s = std::getenv("CGLAB_STATE")) return std::string(s) == "off" ? "" : s;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::string(x) + "/cglab/window.toml";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.config/cglab/window.toml";
  return "";
}

std::vector<std::string> loadWindowState(const std::string& path, const std::vector<StepInfo>& infos,
                                         std::vector<ParamSet>& params) {
  std::vector<std::string> problems;
  std::ifstream in(path);
  if (path.empty() || !in) return problems;  // nothing remembered yet
  std::stringstream text;
  text << in.rdbuf();
  toml::table doc;
  try {
    doc = parseTomlText(text.str(), path);
  } catch (const InputError& e) {
    problems.push_back(trf("%s; the window starts from the defaults, and overwrites it when it quits", e.what()));
    return problems;
  }
  for (size_t k = 0; k < infos.size(); ++k) {
    const toml::table* values = doc["steps"][infos[k].id].as_table();
    if (!values) continue;
    for (const auto& [name, value] : *values) {
      const std::string key(name.str());
      try {
        const auto* v = value.as_string();
        if (!v) throw InputError(trf("parameter '%s' is not a string", key.c_str()));
        if (params[k].has(key) && params[k].decl(key).isText()) requireInput(params[k].decl(key), v->get());
        params[k].set(key, v->get());
      } catch (const InputError& e) {
        problems.push_back(trf("%s, step %s: %s; its default is used", path.c_str(), infos[k].id.c_str(), e.what()));
      }
    }
  }
  return problems;
}

void saveWindowState(const std::string& path, const std::vector<StepInfo>& infos, const std::vector<ParamSet>& params) {
  if (path.empty()) return;
  toml::table doc, steps;
  for (size_t k = 0; k < infos.size(); ++k) {
    const ParamSet defaults(params[k].decls());
    toml::table values;
    for (const auto& [name, text] : params[k].texts())
      if (text != defaults.text(name)) values.insert(name, text);
    if (!values.empty()) steps.insert(infos[k].id, std::move(values));
  }
  doc.insert("steps", std::move(steps));
  std::ostringstream out;
  out << "# CG Lab's window: each step's values, kept when it quits (cglab run --fresh starts from the defaults)\n"
      << doc << "\n";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  writeTextAtomically(path, out.str());
}

}  // namespace cglab
