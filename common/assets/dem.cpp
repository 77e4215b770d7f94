#include "common/assets/dem.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>

#include "common/i18n/text.h"
#include "common/image/image_io.h"
#include "common/image/npz.h"
#include "common/params/params.h"
#include "common/params/numbers.h"

namespace cglab {

namespace {


void convert(const Asset& dem, const std::string& npz, const std::string& png) {
  const auto arrays = readNpz(npz);
  const auto e = arrays.find("elevation");
  if (e == arrays.end() || e->second.shape.size() != 2)
    throw InputError(trf("asset %s: %s has no 2-D 'elevation' array; run assets/fetch %s", dem.name.c_str(), npz.c_str(),
                         dem.name.c_str()));
  const NpyArray& elevation = e->second;
  for (double v : elevation.values)
    if (!std::isfinite(v))
      throw InputError(trf("asset %s: elevation holds NaN or infinity; fill the gaps first", dem.name.c_str()));
  const auto [lo, hi] = std::minmax_element(elevation.values.begin(), elevation.values.end());
  const double min = *lo, range = *hi - *lo;
  // 16 bits resolve range / 65535: 0.013 m for the 840 m of terrain_dem, far below its 1 m steps
  std::vector<std::uint16_t> pixels(elevation.values.size());
  for (size_t k = 0; k < pixels.size(); ++k)
    pixels[k] = std::uint16_t(std::lround(range > 0 ? (elevation.values[k] - min) / range * 65535 : 0));
  Metadata meta = {{"cglab.height.min", shortestText(min)},       {"cglab.height.max", shortestText(*hi)},
                   {"cglab.height.unit", "m"},            {"cglab.source", dem.name + " " + dem.inside},
                   {"cglab.source.sha256", dem.sha256}};
  for (const auto& [name, a] : arrays)
    if (a.values.size() == 1) meta["cglab.dem." + name] = shortestText(a.values[0]);  // dx, dy, xmin, ... as given
  writePng16(png, int(elevation.cols()), int(elevation.rows()), 1, pixels, meta);
}

}  // namespace

std::string demHeightmap(const Asset& dem, const std::string& npz) {
  const std::string png = assetCache() + "/" + dem.name + ".height16.png";
  if (std::filesystem::exists(png) && readMetadata(png)["cglab.source.sha256"] == dem.sha256) return png;
  try {
    convert(dem, npz, png);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // OpenImageIO cannot write there
    throw InputError(trf("asset %s: cannot write %s (%s); set CGLAB_ASSETS to a writable folder", dem.name.c_str(),
                         png.c_str(), e.what()));
  }
  return png;
}

std::string resolveImage(const std::string& param, const std::string& value) {
  const Asset* a = findAsset(value);
  if (a && a->kind == "dem") {
    static std::map<std::string, std::string> converted;  // checked once per process, like resolveInput
    std::string& png = converted[assetCache() + "/" + value];
    if (png.empty()) png = demHeightmap(*a, resolveInput(param, value));  // the archive, its SHA-256 checked
    return png;
  }
  return resolveInput(param, value);
}

}  // namespace cglab
