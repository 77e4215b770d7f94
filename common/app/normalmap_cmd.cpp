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
  double scale = 1;
  SlopeMethod method = SlopeMethod::Central;
  std::string methodName = "central";
  int bits = 8;
  NormalConvention convention = NormalConvention::OpenGL;
  std::string conventionName = "gl";
  bool wrapU = false;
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
    else if (a == "--scale") o.scale = parseScale(value());
    else if (a == "--method") {
      o.methodName = value();
      if (o.methodName == "central") o.method = SlopeMethod::Central;
      else if (o.methodName == "sobel") o.method = SlopeMethod::Sobel;
      else if (o.methodName == "forward") o.method = SlopeMethod::Forward;
      else throw InputError("--method '" + o.methodName + "': give central, sobel or forward");
    } else if (a == "--bits") {
      const std::string& b = value();
      if (b != "8" && b != "16") throw InputError("--bits '" + b + "': give 8 or 16");
      o.bits = std::stoi(b);
    } else if (a == "--convention") {
      o.conventionName = value();
      if (o.conventionName == "gl") o.convention = NormalConvention::OpenGL;
      else if (o.conventionName == "dx") o.convention = NormalConvention::DirectX;
      else throw InputError("--convention '" + o.conventionName + "': give gl (green = +v) or dx (green = -v)");
    } else if (a == "--wrap") o.wrapU = true;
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

Image readHeight(const std::string& path) {
  Image img;
  try {
    img = readImage(path);
  } catch (const InputError& e) {
    throw InputError(std::string("--from-height: ") + e.what());
  }
  for (size_t k = 0; k < img.pixels.size(); ++k)
    if (!std::isfinite(img.pixels[k])) {
      const size_t texel = k / img.channels;
      throw InputError("--from-height '" + path + "' holds NaN or infinity at pixel (" +
                       std::to_string(texel % img.width) + ", " + std::to_string(texel / img.width) +
                       "); give finite heights");
    }
  return img;
}

}  // namespace

int runNormalmapCmd(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "-h" || a == "--help") return std::printf("%s", kUsage), 0;
  const Options o = parse(args);
  const Image height = readHeight(o.height);
  const std::vector<glm::vec3> normals = heightToNormals(height, o.scale, o.method, o.wrapU);
  const std::vector<unsigned char> bytes = encodeNormalMap(normals, height.width, height.height, o.bits, o.convention);

  const Metadata meta{{"cglab.normalmap.source", o.height},
                      {"cglab.normalmap.scale", shortest(o.scale)},
                      {"cglab.normalmap.method", o.methodName},
                      {"cglab.normalmap.convention", o.conventionName},
                      {"cglab.normalmap.bits", std::to_string(o.bits)},
                      {"cglab.normalmap.wrap", o.wrapU ? "u" : "none"},
                      {"cglab.version", CGLAB_VERSION},
                      {"Software", std::string("CG Lab ") + CGLAB_VERSION}};
  if (o.bits == 8) {
    writePng(o.out, height.width, height.height, 3, bytes, meta);
  } else {
    std::vector<std::uint16_t> channels(bytes.size() / 2);
    std::memcpy(channels.data(), bytes.data(), bytes.size());
    writePng16(o.out, height.width, height.height, 3, channels, meta);
  }
  std::printf("wrote %s (%dx%d, RGB%d, %s, scale %s, %s convention)\n", o.out.c_str(), height.width, height.height,
              o.bits, o.methodName.c_str(), shortest(o.scale).c_str(), o.conventionName.c_str());
  return 0;
}

}  // namespace cglab
