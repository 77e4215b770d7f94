// The real assets of assets/manifest (fetched at set-up by assets/fetch into the cache, never committed)
// and the resolution of image / mesh parameters: an asset name or a file path.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cglab {

struct ParamDecl;

struct Asset {
  std::string name, source, inside, sha256, licence, kind, convention;  // the manifest's columns
  std::string file() const;  // its path in the cache
};

const std::vector<Asset>& assetManifest();   // parsed once from assets/manifest
const Asset* findAsset(const std::string& name);
std::string assetCache();  // $CGLAB_ASSETS, else ${XDG_CACHE_HOME:-$HOME/.cache}/cglab

// An asset the project makes from fetched ones instead of fetching it (a derived normal map, say): never
// committed, made into the cache on first use by `make(path)`, which must write atomically, and made again
// when the cached file's metadata lacks an entry of `recipe` (it was made by another recipe).
struct GeneratedAsset {
  std::string name, extension;                   // "lunar_normals_derived", ".png"
  std::map<std::string, std::string> recipe;     // text metadata the made file carries
  std::function<void(const std::string& path)> make;
  std::string file() const;                      // its path in the cache
};
bool registerGeneratedAsset(GeneratedAsset asset);  // for static registration next to its user
const GeneratedAsset* findGeneratedAsset(const std::string& name);
std::vector<std::string> generatedAssetNames();  // every one registered (the browser's site bakes them: `cglab web`)

// An input file for parameter `param`: an asset name gives its cache file, checked against its SHA-256;
// a generated asset's name gives its cache file, made first if needed; anything else must be an existing file. Throws InputError naming the asset or file and the fix.
std::string resolveInput(const std::string& param, const std::string& nameOrPath);
// Throws InputError unless a value of the image or mesh parameter `d` names something: an asset, a generated
// asset, an existing file, or nothing where `d` allows none. Cheap (no download, no read): checked before a
// typed or remembered value replaces the last good one.
void requireInput(const ParamDecl& d, const std::string& nameOrPath);

}  // namespace cglab
