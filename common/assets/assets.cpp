#include "common/assets/assets.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/params/params.h"

namespace cglab {

namespace fs = std::filesystem;

std::string assetCache() {
  if (const char* a = std::getenv("CGLAB_ASSETS"); a && *a) return a;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/cglab";
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.cache/cglab";
}

std::string Asset::file() const { return assetCache() + "/" + name + fs::path(inside).extension().string(); }

const std::vector<Asset>& assetManifest() {
  static const std::vector<Asset> assets = [] {
    std::vector<Asset> list;
    std::ifstream in(std::string(CGLAB_SOURCE_DIR) + "/assets/manifest");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream cols(line);
      Asset a;
      cols >> a.name >> a.source >> a.inside >> a.sha256 >> a.licence >> a.kind >> a.convention;
      if (!a.convention.empty()) list.push_back(a);
    }
    return list;
  }();
  return assets;
}

const Asset* findAsset(const std::string& name) {
  for (const auto& a : assetManifest())
    if (a.name == name) return &a;
  return nullptr;
}

std::string sha256File(const std::string& path) {
  const std::string cmd = "sha256sum '" + path + "' 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "";
  char hex[65] = {};
  const bool ok = std::fscanf(p, "%64s", hex) == 1;
  pclose(p);
  return ok ? hex : "";
}

std::string resolveInput(const std::string& param, const std::string& value) {
  if (const Asset* a = findAsset(value)) {
    static std::map<std::string, bool> verified;  // each cache file is hashed once per process
    const std::string file = a->file();
    if (!fs::exists(file))
      throw InputError(param + "=" + value + ": asset not in the cache " + assetCache() + "; run assets/fetch " +
                       value + " (./cglab does it at set-up)");
    if (!verified[file] && sha256File(file) != a->sha256)
      throw InputError(param + "=" + value + ": cached file " + file + " does not match its SHA-256 in assets/manifest; run assets/fetch " + value + " to fetch it again");
    verified[file] = true;
    return file;
  }
  if (!fs::is_regular_file(value)) {
    std::string names;
    for (const auto& a : assetManifest()) names += (names.empty() ? "" : ", ") + a.name;
    throw InputError(param + "=" + value + ": no such file or asset; give a file path or one of: " + names);
  }
  return value;
}

}  // namespace cglab
