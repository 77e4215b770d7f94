#include "common/assets/assets.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/assets/sha256.h"
#include "common/i18n/text.h"
#include "common/image/image_io.h"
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

std::string GeneratedAsset::file() const { return assetCache() + "/" + name + extension; }

namespace {

std::vector<GeneratedAsset>& generatedAssets() {
  static std::vector<GeneratedAsset> list;
  return list;
}

bool carriesRecipe(const std::string& file, const std::map<std::string, std::string>& recipe) {
  if (!fs::exists(file)) return false;
  Metadata meta;
  try {
    meta = readMetadata(file);
  } catch (const InputError&) {
    return false;  // unreadable: made again
  }
  for (const auto& [key, value] : recipe)
    if (auto it = meta.find(key); it == meta.end() || it->second != value) return false;
  return true;
}

// The cache file of a generated asset, made when missing or stale; checked once per process.
std::string generatedFile(const std::string& param, const GeneratedAsset& g) {
  static std::map<std::string, bool> current;
  const std::string file = g.file();
  if (current[file]) return file;
  if (!carriesRecipe(file, g.recipe)) {
    try {
      fs::create_directories(assetCache());
      g.make(file);
    } catch (const InputError& e) {
      throw InputError(trf("%s=%s: %s", param.c_str(), g.name.c_str(), e.what()));
    }
  }
  current[file] = true;
  return file;
}

}  // namespace

bool registerGeneratedAsset(GeneratedAsset asset) {
  generatedAssets().push_back(std::move(asset));
  return true;
}

std::vector<std::string> generatedAssetNames() {
  std::vector<std::string> names;
  for (const auto& g : generatedAssets()) names.push_back(g.name);
  return names;
}

const GeneratedAsset* findGeneratedAsset(const std::string& name) {
  for (const auto& g : generatedAssets())
    if (g.name == name) return &g;
  return nullptr;
}

std::string resolveInput(const std::string& param, const std::string& value) {
  if (const Asset* a = findAsset(value)) {
    static std::map<std::string, bool> verified;  // each cache file is hashed once per process
    const std::string file = a->file();
    if (!fs::exists(file))
      throw InputError(trf("%s=%s: asset not in the cache %s; run assets/fetch %s (./cglab does it at set-up)",
                           param.c_str(), value.c_str(), assetCache().c_str(), value.c_str()));
    if (!verified[file] && sha256File(file) != a->sha256)
      throw InputError(trf("%s=%s: cached file %s does not match its SHA-256 in assets/manifest; run assets/fetch %s to "
                           "fetch it again",
                           param.c_str(), value.c_str(), file.c_str(), value.c_str()));
    verified[file] = true;
    return file;
  }
  if (const GeneratedAsset* g = findGeneratedAsset(value)) return generatedFile(param, *g);
  if (!fs::is_regular_file(value)) {
    std::string names;
    for (const auto& a : assetManifest()) names += (names.empty() ? "" : ", ") + a.name;
    for (const auto& g : generatedAssets()) names += ", " + g.name;
    throw InputError(trf("%s=%s: no such file or asset; give a file path or one of: %s", param.c_str(), value.c_str(),
                         names.c_str()));
  }
  return value;
}

void requireInput(const ParamDecl& d, const std::string& nameOrPath) {
  if (nameOrPath.empty() || findAsset(nameOrPath) || findGeneratedAsset(nameOrPath) || std::filesystem::exists(nameOrPath))
    return;  // empty: ParamSet::set refuses it where the parameter does not allow none
  throw InputError(trf("parameter '%s': no asset or file '%s'; give %s", d.name.c_str(), nameOrPath.c_str(),
                       d.rangeText().c_str()));
}

}  // namespace cglab
