#include "common/app/normalmap_cmd.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/image/image_io.h"
#include "common/image/normalmap.h"
#include "common/params/params.h"

namespace cglab {

namespace {

namespace fs = std::filesystem;

const char* kUsage =
    "usage: cglab normalmap --from-height H.png -o N.png [--scale S] [--method central|sobel|forward]\n"
    "                       [--bits 8|16] [--convention gl|dx] [--wrap]\n"
    "  --scale S       height of a full-white texel in texel widths (default 1; negative inverts the relief)\n"
    "  --method        slope estimate: central (2nd order, default), sobel (smoothed), forward (1st order)\n"
    "  --bits          8 (default) or 16 bits a channel\n"
    "  --convention    gl: green = +v (default), dx: green = -v\n"
    "  --wrap          the height map is periodic in u (equirectangular maps); v is never wrapped\n";

// A 16-bit step (1/65535) at this scale already rises 15 texel widths per texel: normals within 4° of the
// horizon, nothing left to resolve. The bound keeps every slope far from overflow.
constexpr double kMaxScale = 1e6;

struct Options {
  std::string height, out;
  NormalMapRecipe recipe;
};

std::string shortest(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

double parseScale(const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) ||
      std::abs(v) > kMaxScale)
    throw InputError("--scale '" + text + "': give the height of full white in texel widths, a number with |S| <= " +
                     shortest(kMaxScale) + ", e.g. --scale 4");
  return v;
}

Options parse(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + " needs a value; see cglab normalmap --help");
      return args[++i];
    };
    if (a == "--from-height") o.height = value();
    else if (a == "-o" || a == "--output") o.out = value();
    else if (a == "--scale") o.recipe.scale = parseScale(value());
    else if (a == "--method") {
      const std::string& m = value();
      if (m == "central") o.recipe.method = SlopeMethod::Central;
      else if (m == "sobel") o.recipe.method = SlopeMethod::Sobel;
      else if (m == "forward") o.recipe.method = SlopeMethod::Forward;
      else throw InputError("--method '" + m + "': give central, sobel or forward");
    } else if (a == "--bits") {
      const std::string& b = value();
      if (b != "8" && b != "16") throw InputError("--bits '" + b + "': give 8 or 16");
      o.recipe.bits = std::stoi(b);
    } else if (a == "--convention") {
      const std::string& c = value();
      if (c == "gl") o.recipe.convention = NormalConvention::OpenGL;
      else if (c == "dx") o.recipe.convention = NormalConvention::DirectX;
      else throw InputError("--convention '" + c + "': give gl (green = +v) or dx (green = -v)");
    } else if (a == "--wrap") o.recipe.wrapU = true;
    else throw InputError("normalmap: unexpected '" + a + "'; see cglab normalmap --help");
  }
  if (o.height.empty()) throw InputError("normalmap needs --from-height H.png, the grey height map to convert");
  if (o.out.empty()) throw InputError("normalmap needs -o N.png, the normal map to write");
  if (fs::path(o.out).extension() != ".png") throw InputError("-o '" + o.out + "': give a file name ending in .png");
  const fs::path folder = fs::path(o.out).parent_path();
  if (!folder.empty() && !fs::is_directory(folder))
    throw InputError("-o '" + o.out + "': folder '" + folder.string() + "' does not exist; create it first");
  std::error_code ec;
  if (fs::equivalent(o.height, o.out, ec))
    throw InputError("-o '" + o.out + "' is the height map itself; give another file name");
  return o;
}

}  // namespace

int runNormalmapCmd(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "-h" || a == "--help") return std::printf("%s", kUsage), 0;
  const Options o = parse(args);
  const glm::ivec2 size = writeNormalMapFromHeight(o.height, o.out, o.recipe);
  const char* methods[] = {"central", "sobel", "forward"};
  std::printf("wrote %s (%dx%d, RGB%d, %s, scale %s, %s convention)\n", o.out.c_str(), size.x, size.y,
              o.recipe.bits, methods[int(o.recipe.method)], shortest(o.recipe.scale).c_str(),
              o.recipe.convention == NormalConvention::OpenGL ? "gl" : "dx");
  return 0;
}

}  // namespace cglab
