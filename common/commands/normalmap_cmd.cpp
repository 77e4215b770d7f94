#include "common/commands/normalmap_cmd.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/commands/command_line.h"
#include "common/i18n/text.h"
#include "common/image/image_io.h"
#include "common/image/normalmap.h"
#include "common/params/params.h"
#include "common/params/numbers.h"

namespace cglab {

namespace {

namespace fs = std::filesystem;

// A 16-bit step (1/65535) at this scale already rises 15 texel widths per texel: normals within 4° of the
// horizon, nothing left to resolve. The bound keeps every slope far from overflow.
constexpr double kMaxScale = 1e6;

struct Options {
  std::string height, out;
  NormalMapRecipe recipe;
};


double parseScale(const std::string& text) {
  const double v = parseNumber(text).value_or(NAN);
  if (!std::isfinite(v) || std::abs(v) > kMaxScale)
    throw InputError(trf("--scale '%s': give the height of full white in texel widths, a number with |S| <= %s, e.g. "
                         "--scale 4",
                         text.c_str(), shortestText(kMaxScale).c_str()));
  return v;
}

// false: --help was printed
bool parse(const std::vector<std::string>& args, Options& o) {
  CLI::App app("A tangent-space normal map from a grey height map.", "cglab normalmap");
  describeCommand(app);
  std::string scale, method, bits, convention;
  app.add_option("--from-height", o.height, "the height map to convert (grey; 8 or 16 bits)")->type_name("H.png");
  app.add_option("-o,--output", o.out, "the normal map to write")->type_name("N.png");
  app.add_option("--scale", scale, "height of a full-white texel in texel widths (default 1; negative inverts the relief)")
      ->type_name("S");
  app.add_option("--method", method, "slope estimate: central (2nd order, default), sobel (smoothed), forward (1st order)")
      ->type_name("central|sobel|forward");
  app.add_option("--bits", bits, "8 (default) or 16 bits a channel")->type_name("8|16");
  app.add_option("--convention", convention, "gl: green = +v (default), dx: green = -v")->type_name("gl|dx");
  app.add_flag("--wrap", o.recipe.wrapU, "the height map is periodic in u (equirectangular maps); v is never wrapped");
  if (!parseCommand(app, args)) return false;
  if (!scale.empty()) o.recipe.scale = parseScale(scale);
  if (method == "sobel") o.recipe.method = SlopeMethod::Sobel;
  else if (method == "forward") o.recipe.method = SlopeMethod::Forward;
  else if (!method.empty() && method != "central")
    throw InputError(trf("--method '%s': give central, sobel or forward", method.c_str()));
  if (!bits.empty() && bits != "8" && bits != "16") throw InputError(trf("--bits '%s': give 8 or 16", bits.c_str()));
  if (!bits.empty()) o.recipe.bits = std::stoi(bits);
  if (convention == "dx") o.recipe.convention = NormalConvention::DirectX;
  else if (!convention.empty() && convention != "gl")
    throw InputError(trf("--convention '%s': give gl (green = +v) or dx (green = -v)", convention.c_str()));
  if (o.height.empty()) throw InputError(tr("normalmap needs --from-height H.png, the grey height map to convert"));
  if (o.out.empty()) throw InputError(tr("normalmap needs -o N.png, the normal map to write"));
  if (fs::path(o.out).extension() != ".png") throw InputError(trf("-o '%s': give a file name ending in .png", o.out.c_str()));
  const fs::path folder = fs::path(o.out).parent_path();
  if (!folder.empty() && !fs::is_directory(folder))
    throw InputError(trf("-o '%s': folder '%s' does not exist; create it first", o.out.c_str(), folder.c_str()));
  std::error_code ec;
  if (fs::equivalent(o.height, o.out, ec))
    throw InputError(trf("-o '%s' is the height map itself; give another file name", o.out.c_str()));
  return true;
}

}  // namespace

int runNormalmapCmd(const std::vector<std::string>& args) {
  Options o;
  if (!parse(args, o)) return 0;
  const glm::ivec2 size = writeNormalMapFromHeight(o.height, o.out, o.recipe);
  const char* methods[] = {"central", "sobel", "forward"};
  std::printf("%s\n", trf("wrote %s (%dx%d, RGB%d, %s, scale %s, %s convention)", o.out.c_str(), size.x, size.y,
                           o.recipe.bits, methods[int(o.recipe.method)], shortestText(o.recipe.scale).c_str(),
                           o.recipe.convention == NormalConvention::OpenGL ? "gl" : "dx")
                           .c_str());
  return 0;
}

}  // namespace cglab
