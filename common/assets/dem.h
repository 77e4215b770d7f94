// Digital elevation models as height maps. A DEM asset (manifest kind `dem`: an .npz whose `elevation`
// array holds metres, row 0 the northern edge) becomes a 16-bit grey PNG in the asset cache on first use,
// h = (e − min) / (max − min), its range and the archive's other scalars kept in the PNG's metadata.
#pragma once

#include <string>

#include "common/assets/assets.h"

namespace cglab {

// The converted PNG of a DEM asset whose archive is `npz`: made (atomically) when missing or when it was
// made from another archive.
std::string demHeightmap(const Asset& dem, const std::string& npz);
// The file an image parameter reads: a DEM asset's converted PNG, else resolveInput's file.
std::string resolveImage(const std::string& param, const std::string& nameOrPath);

}  // namespace cglab
