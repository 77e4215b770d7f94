// The real assets: in the cache with their manifest checksums, the manifest's normal-map conventions
// confirmed by the data itself, and the clear errors for a missing or corrupted asset.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/assets/assets.h"
#include "common/image/image_io.h"
#include "common/params/params.h"

using namespace cglab;
namespace fs = std::filesystem;

TEST(Assets, EveryManifestAssetIsCachedWithItsChecksum) {
  ASSERT_GE(assetManifest().size(), 8u);
  for (const Asset& a : assetManifest()) {
    SCOPED_TRACE(a.name);
    EXPECT_EQ(a.sha256.size(), 64u);
    EXPECT_NO_THROW(resolveInput("test", a.name)) << "run assets/fetch (./cglab does at set-up)";
  }
}

// Green against the slope of the matching height map: OpenGL convention (green = +V) stores
// n_y ∝ −∂h/∂v, so green correlates positively with −∂h/∂v; a DirectX map negatively.
double greenSlopeCorrelation(const std::string& normalAsset, const std::string& heightAsset) {
  const Image n = readImage(resolveInput("n", normalAsset)), h = readImage(resolveInput("h", heightAsset));
  double sxy = 0, sxx = 0, syy = 0;
  const int w = n.width, hh = n.height;
  for (int y = 1; y + 1 < hh; ++y)
    for (int x = 0; x < w; ++x) {
      // nearest height texel; rows grow downwards, v upwards: −∂h/∂v = (h[row+1] − h[row−1]) / 2
      auto height = [&](int xi, int yi) {
        const int hx = xi * h.width / w, hy = yi * h.height / hh;
        return double(h.pixels[(size_t(hy) * h.width + hx) * h.channels]);
      };
      const double slope = (height(x, y + 1) - height(x, y - 1)) / 2;
      const double green = n.pixels[(size_t(y) * w + x) * n.channels + 1] - 0.5;
      sxy += slope * green, sxx += slope * slope, syy += green * green;
    }
  return sxy / std::sqrt(sxx * syy);
}

// Measured: red follows −∂h/∂u in both maps (+0.95 stone, +0.74 moon), so the heights are not inverted,
// and green follows +∂h/∂v (−0.96 stone, −0.85 moon): both are DirectX maps, the stone too.
TEST(Assets, NormalMapConventionsAreWhatTheManifestDeclares) {
  for (const auto& [normal, height] : {std::pair{"stone_normal", "stone_height"}, std::pair{"moon_normals", "lunar_height"}}) {
    SCOPED_TRACE(normal);
    const double c = greenSlopeCorrelation(normal, height);
    RecordProperty(normal, std::to_string(c));
    if (findAsset(normal)->convention == "gl")
      EXPECT_GT(c, 0.3) << "the data says DirectX: green follows +dh/dv";
    else
      EXPECT_LT(c, -0.3) << "the data says OpenGL: green follows -dh/dv";
  }
}

TEST(Assets, MissingOrCorruptedCacheFileNamesTheAssetAndTheFix) {
  const fs::path cache = fs::path(CGLAB_TEST_TMP) / "asset-cache";
  fs::create_directories(cache);
  setenv("CGLAB_ASSETS", cache.c_str(), 1);
  auto message = [](const std::string& value) {
    try {
      resolveInput("normal_map", value);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  fs::remove(cache / "stone_normal.png");
  EXPECT_NE(message("stone_normal").find("normal_map=stone_normal: asset not in the cache"), std::string::npos);
  EXPECT_NE(message("stone_normal").find("run assets/fetch stone_normal"), std::string::npos);
  std::ofstream(cache / "stone_normal.png") << "not the real file";
  EXPECT_NE(message("stone_normal").find("does not match its SHA-256"), std::string::npos);
  EXPECT_NE(message("no_such_thing").find("no such file or asset; give a file path or one of: moon_color"), std::string::npos);
  unsetenv("CGLAB_ASSETS");
}
