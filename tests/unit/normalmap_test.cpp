// Normal maps on the CPU: height -> normal against analytic slopes and their orders of accuracy, the
// row-order and green conventions, the precision of each encoding, and `cglab normalmap`'s bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include <glm/gtc/constants.hpp>

#include "common/commands/normalmap_cmd.h"
#include "common/image/normalmap.h"
#include "common/params/params.h"
#include "common/measure/statistics.h"

using namespace cglab;
using cglab::nanMax;
namespace fs = std::filesystem;

namespace {

// A grey height image from h(i, y) with i the column and y the row counted from the bottom (y grows with v).
Image heightImage(int w, int h, const std::function<double(int, int)>& f) {
  Image img;
  img.width = w, img.height = h, img.channels = 1;
  img.pixels.resize(size_t(w) * h);
  for (int r = 0; r < h; ++r)
    for (int i = 0; i < w; ++i) img.pixels[size_t(r) * w + i] = float(f(i, h - 1 - r));
  return img;
}

// The encoded channel codes as readImage returns them: code / max.
Image asImage(const std::vector<unsigned char>& bytes, int w, int h, int bits) {
  Image img;
  img.width = w, img.height = h, img.channels = 3;
  img.pixels.resize(size_t(w) * h * 3);
  for (size_t k = 0; k < img.pixels.size(); ++k) {
    if (bits == 8) {
      img.pixels[k] = bytes[k] / 255.0f;
    } else {
      std::uint16_t v;
      std::memcpy(&v, &bytes[2 * k], sizeof v);
      img.pixels[k] = float(v / 65535.0);
    }
  }
  return img;
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

// n directions spread evenly over the hemisphere z ≥ 0 by solid angle (a Fibonacci spiral): z = (k + ½)/n
// is uniform in cos θ, which is uniform in solid angle, and the azimuth turns by the golden angle.
std::vector<glm::vec3> hemisphereField(int n) {
  const double goldenAngle = glm::pi<double>() * (3 - std::sqrt(5.0));
  std::vector<glm::vec3> field;
  for (int k = 0; k < n; ++k) {
    const double z = (k + 0.5) / n, s = std::sqrt(1 - z * z);
    field.emplace_back(glm::dvec3(s * std::cos(goldenAngle * k), s * std::sin(goldenAngle * k), z));
  }
  return field;
}

// The largest angle between heightToNormals and the exact normal of the surface Z = A f(X, Y) over the unit
// square, sampled with n texels a side. Heights are in texel widths, so the same surface at spacing
// 1/(n−1) needs scale = A (n−1).
double maxErrorDeg(int n, SlopeMethod m, double A, const std::function<double(double, double)>& f,
                   const std::function<glm::dvec2(double, double)>& gradient) {
  const double spacing = 1.0 / (n - 1);
  const Image img = heightImage(n, n, [&](int i, int y) { return f(i * spacing, y * spacing); });
  const std::vector<glm::vec3> normals = heightToNormals(img, A / spacing, m);
  double worst = 0;
  for (int r = 0; r < n; ++r)
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 g = A * gradient(i * spacing, (n - 1 - r) * spacing);
      worst = nanMax(worst, angleDeg(normals[size_t(r) * n + i], glm::dvec3(-g.x, -g.y, 1)));
    }
  return worst;
}

// A sine bump with slopes of either sign in x and y and non-zero third derivatives.
double sineBump(double x, double y) { return 0.5 + 0.5 * std::sin(2 * x + 0.3) * std::cos(1.5 * y - 0.2); }
glm::dvec2 sineBumpGradient(double x, double y) {
  return {std::cos(2 * x + 0.3) * std::cos(1.5 * y - 0.2), -0.75 * std::sin(2 * x + 0.3) * std::sin(1.5 * y - 0.2)};
}

// Each test writes into its own folder: CTest runs them in parallel.
fs::path testDir() {
  const fs::path d =
      fs::path(CGLAB_TEST_TMP) / "normalmap" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

// h = u = i/(w−1) rises by scale/(w−1) texel widths per texel: N = normalize(−scale/(w−1), 0, 1) at every
// texel, the borders included (their differences are one-sided, not clamped).
TEST(NormalMap, LinearRampInUGivesTheExactConstantNormal) {
  const int w = 9, h = 5;
  const double scale = 3;
  const Image ramp = heightImage(w, h, [&](int i, int) { return double(i) / (w - 1); });
  const glm::dvec3 expected = glm::normalize(glm::dvec3(-scale / (w - 1), 0, 1));
  for (SlopeMethod m : {SlopeMethod::Central, SlopeMethod::Sobel, SlopeMethod::Forward}) {
    const std::vector<glm::vec3> n = heightToNormals(ramp, scale, m);
    ASSERT_EQ(n.size(), size_t(w) * h);
    for (size_t t = 0; t < n.size(); ++t)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(n[t][c], expected[c], 1e-6) << "method " << int(m) << " texel " << t;
  }
}

// Row 0 is v = 1: a height that rises towards the image top rises with v, and the normal leans to −v
// (N.y < 0), so in OpenGL convention green drops below 128; in DirectX convention it rises above.
TEST(NormalMap, HeightRisingTowardsTheImageTopTiltsTheNormalToMinusV) {
  const int w = 4, h = 7;
  const double scale = 2;
  Image ramp = heightImage(w, h, [&](int, int y) { return double(y) / (h - 1); });
  EXPECT_FLOAT_EQ(ramp.pixels[0], 1.0f);  // row 0, the top, is the highest
  const glm::dvec3 expected = glm::normalize(glm::dvec3(0, -scale / (h - 1), 1));
  const std::vector<glm::vec3> n = heightToNormals(ramp, scale, SlopeMethod::Central);
  for (const glm::vec3& v : n)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[c], expected[c], 1e-6);
  EXPECT_LT(encodeNormalMap(n, w, h, 8, NormalConvention::OpenGL)[1], 128);
  EXPECT_GT(encodeNormalMap(n, w, h, 8, NormalConvention::DirectX)[1], 128);
}

// The plane h = (2i + 3y)/40 at scale −4 leans towards +u and +v: N = normalize(4·2/40, 4·3/40, 1) at every texel.
TEST(NormalMap, NegativeScaleInvertsTheRelief) {
  const Image plane = heightImage(6, 5, [](int i, int y) { return (2.0 * i + 3.0 * y) / 40; });
  const glm::dvec3 expected = glm::normalize(glm::dvec3(0.2, 0.3, 1));
  for (SlopeMethod m : {SlopeMethod::Central, SlopeMethod::Sobel, SlopeMethod::Forward})
    for (const glm::vec3& n : heightToNormals(plane, -4, m))
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(n[c], expected[c], 1e-6) << "method " << int(m);
}

// A colour height map counts by its Rec.709 luminance: red rising from 0 to 1 across the row, the rest 0, is a
// height rising by 0.2126/(w−1) per texel: N = normalize(−10·0.2126/(w−1), 0, 1).
TEST(NormalMap, ColourHeightMapUsesRec709Luminance) {
  const int w = 5, h = 3;
  const Image grey = heightImage(w, h, [&](int i, int) { return double(i) / (w - 1); });
  Image red;
  red.width = w, red.height = h, red.channels = 3;
  for (float g : grey.pixels) red.pixels.insert(red.pixels.end(), {g, 0.0f, 0.0f});
  const glm::dvec3 expected = glm::normalize(glm::dvec3(-10 * 0.2126 / (w - 1), 0, 1));
  for (const glm::vec3& n : heightToNormals(red, 10, SlopeMethod::Central))
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(n[c], expected[c], 1e-6);
}

// Central differences are exact on a parabola; forward differences give the slope half a texel further
// on (docs/architecture.md), so on the bowl they equal the exact slope at (i + ½, y + ½), and at the texel they
// are first order.
TEST(NormalMap, BowlCentralIsExactForwardIsShiftedHalfATexel) {
  const int n = 17;
  const double A = 0.8, c = 0.4;
  const auto bowl = [c](double x, double y) { return (x - c) * (x - c) + (y - c) * (y - c); };
  const auto bowlGradient = [c](double x, double y) { return glm::dvec2(2 * (x - c), 2 * (y - c)); };
  EXPECT_LT(maxErrorDeg(n, SlopeMethod::Central, A, bowl, bowlGradient), 1e-4);

  const double spacing = 1.0 / (n - 1);
  const Image img = heightImage(n, n, [&](int i, int y) { return bowl(i * spacing, y * spacing); });
  const std::vector<glm::vec3> fwd = heightToNormals(img, A / spacing, SlopeMethod::Forward);
  for (int r = 1; r < n; ++r)  // row 0 is the top row, where there is no y + 1
    for (int i = 0; i + 1 < n; ++i) {
      const glm::dvec2 g = A * bowlGradient((i + 0.5) * spacing, (n - 1 - r + 0.5) * spacing);
      EXPECT_LT(angleDeg(fwd[size_t(r) * n + i], glm::dvec3(-g.x, -g.y, 1)), 1e-4) << "column " << i << " row " << r;
    }
  const double e1 = maxErrorDeg(n, SlopeMethod::Forward, A, bowl, bowlGradient);
  const double e2 = maxErrorDeg(2 * n - 1, SlopeMethod::Forward, A, bowl, bowlGradient);
  EXPECT_NEAR(e1 / e2, 2, 0.2) << e1 << " " << e2;
}

// Halving the spacing on a smooth surface: error / 4 for central and Sobel (second order, borders
// included), error / 2 for forward (first order). Measured ratios 3.9, 3.9 and 2.0. Past ~129 texels the
// float heights' rounding, multiplied by a scale that grows as the spacing shrinks, takes over.
TEST(NormalMap, OrderOfAccuracyOnASineBump) {
  const double A = 0.5;
  struct Expect {
    SlopeMethod m;
    double ratio;
  };
  for (const Expect e : {Expect{SlopeMethod::Central, 4}, Expect{SlopeMethod::Sobel, 4}, Expect{SlopeMethod::Forward, 2}}) {
    const double coarse = maxErrorDeg(17, e.m, A, sineBump, sineBumpGradient);
    const double fine = maxErrorDeg(33, e.m, A, sineBump, sineBumpGradient);
    const double finer = maxErrorDeg(65, e.m, A, sineBump, sineBumpGradient);
    EXPECT_NEAR(coarse / fine, e.ratio, 0.1 * e.ratio) << "method " << int(e.m) << ": " << coarse << " " << fine;
    EXPECT_NEAR(fine / finer, e.ratio, 0.1 * e.ratio) << "method " << int(e.m) << ": " << fine << " " << finer;
  }
}

// wrapU: column w−1 neighbours column 0. On a sine with whole periods across the map, the central
// difference is cos(a)·sin(d)/2 per unit amplitude at every column; unwrapped, the border columns differ.
TEST(NormalMap, WrapMakesTheMapPeriodicInU) {
  const int w = 16, h = 3;
  const double d = 2 * glm::pi<double>() / w, scale = 5;
  const Image img = heightImage(w, h, [&](int i, int) { return 0.5 + 0.5 * std::sin(d * (i + 0.5)); });
  const std::vector<glm::vec3> wrapped = heightToNormals(img, scale, SlopeMethod::Central, true);
  const std::vector<glm::vec3> clamped = heightToNormals(img, scale, SlopeMethod::Central, false);
  for (int i = 0; i < w; ++i) {
    const double slope = scale * 0.5 * std::cos(d * (i + 0.5)) * std::sin(d);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-slope, 0, 1));
    EXPECT_LT(angleDeg(wrapped[size_t(w) + i], expected), 1e-4) << "column " << i;
    if (i > 0 && i < w - 1) {
      EXPECT_EQ(clamped[size_t(w) + i], wrapped[size_t(w) + i]);
    }
  }
  EXPECT_GT(angleDeg(clamped[size_t(w)], wrapped[size_t(w)]), 0.1);
}

// DirectX convention stores −y in green and nothing else changes: byte for byte it is the OpenGL encoding
// of the normals mirrored in y. By hand for (0, 5/13, 12/13): red 127.5 -> 128, blue (25/13)/2·255 = 245.19 -> 245,
// green (18/13)/2·255 = 176.54 -> 177 in OpenGL, (8/13)/2·255 = 78.46 -> 78 in DirectX.
TEST(NormalMap, DirectXConventionFlipsOnlyGreen) {
  const glm::vec3 n13(0, 5 / 13.0f, 12 / 13.0f);
  EXPECT_EQ(encodeNormalMap({n13}, 1, 1, 8, NormalConvention::OpenGL), (std::vector<unsigned char>{128, 177, 245}));
  EXPECT_EQ(encodeNormalMap({n13}, 1, 1, 8, NormalConvention::DirectX), (std::vector<unsigned char>{128, 78, 245}));
  std::vector<glm::vec3> n = hemisphereField(24), mirrored;
  for (const glm::vec3& v : n) mirrored.emplace_back(v.x, -v.y, v.z);
  const int w = int(n.size());
  for (int bits : {8, 16}) {
    const auto dx = encodeNormalMap(n, w, 1, bits, NormalConvention::DirectX);
    const auto gl = encodeNormalMap(n, w, 1, bits, NormalConvention::OpenGL);
    EXPECT_EQ(dx, encodeNormalMap(mirrored, w, 1, bits, NormalConvention::OpenGL));
    for (size_t t = 0; t < n.size(); ++t)
      for (int c : {0, 2})
        for (int b = 0; b < bits / 8; ++b) {
          const size_t k = (3 * t + c) * (bits / 8) + b;
          EXPECT_EQ(dx[k], gl[k]);
        }
    const std::vector<glm::vec3> back = decodeNormalMap(asImage(dx, w, 1, bits), NormalConvention::DirectX);
    for (size_t t = 0; t < n.size(); ++t) EXPECT_LT(angleDeg(back[t], n[t]), 0.5);
  }
}

// Our encoder against our decoder: the codes themselves are checked by hand in DirectXConventionFlipsOnlyGreen
// and FlatNormalComesBackTiltedByAThirdOfADegree.
TEST(NormalMap, RoundTripErrorBounds) {
  const std::vector<glm::vec3> n = hemisphereField(4096);
  const int w = int(n.size());
  for (const auto& [bits, bound] : {std::pair{8, 0.5}, std::pair{16, 0.01}}) {
    const auto bytes = encodeNormalMap(n, w, 1, bits, NormalConvention::OpenGL);
    ASSERT_EQ(bytes.size(), n.size() * 3 * (bits / 8));
    const std::vector<glm::vec3> back = decodeNormalMap(asImage(bytes, w, 1, bits), NormalConvention::OpenGL);
    double worst = 0;
    for (size_t t = 0; t < n.size(); ++t) worst = nanMax(worst, angleDeg(back[t], n[t]));
    EXPECT_LT(worst, bound) << bits << " bits";
  }
}

// (0+1)/2·255 = 127.5 rounds to 128, and 2·128/255 − 1 = 1/255 in x and y: atan(√2/255) = 0.318°.
TEST(NormalMap, FlatNormalComesBackTiltedByAThirdOfADegree) {
  const auto bytes = encodeNormalMap({glm::vec3(0, 0, 1)}, 1, 1, 8, NormalConvention::OpenGL);
  EXPECT_EQ(bytes, (std::vector<unsigned char>{128, 128, 255}));
  const glm::vec3 n = decodeNormalMap(asImage(bytes, 1, 1, 8), NormalConvention::OpenGL)[0];
  EXPECT_NEAR(angleDeg(n, glm::dvec3(0, 0, 1)), glm::degrees(std::atan(std::sqrt(2.0) / 255)), 1e-4);
  EXPECT_NEAR(angleDeg(n, glm::dvec3(0, 0, 1)), 0.32, 0.005);
}

// docs/architecture.md: RGB8 mean 0.17°, max 0.39° (√3/255 rad = 0.389°: a half step in all three channels, at
// right angles to N); two channels with z rebuilt reach 5.7° near the horizon. Field: hemisphereField(100000).
// Measured on it: RGB8 mean 0.170° max 0.384°, RGB16 0.0007° / 0.0015°, RG8 0.467° / 5.86°.
// The means in closed form: rounding adds e, uniform in the cube ±δ = ±1/(2^bits − 1), and the angle ≈ |e × N|;
// over N spread evenly that is (π/4)·E|e|, and E|e| = (√3/4 + ln(2 + √3)/2 − π/24)·δ, the mean distance from a
// cube's centre in half-sides: 0.1695° at 8 bits. RG8's maximum, at the field's lowest z, has no closed form.
TEST(NormalMap, EncodingErrorsMatchTheMeasuredFacts) {
  const double cubeMean = std::sqrt(3.0) / 4 + std::log(2 + std::sqrt(3.0)) / 2 - glm::pi<double>() / 24;
  const std::vector<EncodingError> e = measureEncodingErrors(hemisphereField(100000));
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].bytesPerTexel, 3u);
  EXPECT_EQ(e[1].bytesPerTexel, 6u);
  EXPECT_EQ(e[2].bytesPerTexel, 2u);
  EXPECT_NEAR(e[0].meanDeg, glm::degrees(glm::pi<double>() / 4 * cubeMean / 255), 0.001);
  EXPECT_NEAR(e[1].meanDeg, glm::degrees(glm::pi<double>() / 4 * cubeMean / 65535), 5e-6);
  EXPECT_GT(e[0].maxDeg, 0.35);
  EXPECT_LT(e[0].maxDeg, glm::degrees(std::sqrt(3.0) / 255) + 1e-9);
  EXPECT_LT(e[1].maxDeg, 0.01);
  EXPECT_NEAR(e[2].maxDeg, 5.7, 0.5);
  EXPECT_GT(e[2].meanDeg, e[0].meanDeg);
}

// Every bad input: InputError with a one-line message naming the option, and no file left behind.
TEST(NormalMapCmd, BadInputThrowsNamingTheOptionAndLeavesNoFile) {
  const fs::path dir = testDir();
  const std::string height = (dir / "h.png").string(), corrupt = (dir / "corrupt.png").string();
  writePng(height, 4, 4, 1, std::vector<unsigned char>(16, 100));
  std::ofstream(corrupt) << "not a png";
  const std::string out = (dir / "n.png").string();
  struct Case {
    std::vector<std::string> args;
    std::string mustContain;
  };
  const std::vector<Case> cases = {
      {{"--from-height", (dir / "missing.png").string(), "-o", out}, "--from-height"},
      {{"--from-height", corrupt, "-o", out}, "--from-height"},
      {{"-o", out}, "--from-height"},
      {{"--from-height", height}, "-o"},
      {{"--from-height", height, "-o", (dir / "no/such/folder/n.png").string()}, "-o"},
      {{"--from-height", height, "-o", (dir / "n.tga").string()}, "-o"},
      {{"--from-height", height, "-o", height}, "-o"},
      {{"--from-height", height, "-o", out, "--scale", "nan"}, "--scale"},
      {{"--from-height", height, "-o", out, "--scale", "inf"}, "--scale"},
      {{"--from-height", height, "-o", out, "--scale", "-inf"}, "--scale"},
      {{"--from-height", height, "-o", out, "--scale", "2x"}, "--scale"},
      {{"--from-height", height, "-o", out, "--scale", "1e7"}, "--scale"},
      {{"--from-height", height, "-o", out, "--scale"}, "--scale"},
      {{"--from-height", height, "-o", out, "--method", "median"}, "--method"},
      {{"--from-height", height, "-o", out, "--bits", "12"}, "--bits"},
      {{"--from-height", height, "-o", out, "--convention", "vulkan"}, "--convention"},
      {{"--from-height", height, "-o", out, "--frobnicate"}, "--frobnicate"},
  };
  for (const Case& c : cases) {
    std::string what = "(nothing thrown)";
    try {
      runNormalmapCmd(c.args);
    } catch (const InputError& e) {
      what = e.what();
    }
    EXPECT_NE(what.find(c.mustContain), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
    EXPECT_EQ(files, 2u) << "a file was left behind after: " << what;
  }
}

// A 16-bit height map in, 8- and 16-bit maps out: readable, the right size, the metadata, and the exact
// normals, to the encoding's precision. h = ½ + ½ sin(αi + 0.3) cos(βy − 0.2), one period across the row
// (α = 2π/w) so that --wrap joins its ends: central differences of a sine are exact, ∂h/∂i = ½ sin α cos(αi + 0.3)
// cos(βy − 0.2), and Sobel's [1 2 1]/4 across scales a sine by (1 + cos β)/2 in y, (1 + cos α)/2 in u, on every
// row but the first and the last (where it does not smooth).
TEST(NormalMapCmd, WritesAReadableMapWithItsMetadata) {
  const fs::path dir = testDir();
  const int w = 12, h = 7;
  const double alpha = 2 * glm::pi<double>() / w, beta = 0.75, scale = 2.5;
  const auto relief = [&](int i, int y) { return 0.5 + 0.5 * std::sin(alpha * i + 0.3) * std::cos(beta * y - 0.2); };
  std::vector<std::uint16_t> heights;
  for (int r = 0; r < h; ++r)
    for (int i = 0; i < w; ++i) heights.push_back(std::uint16_t(std::lround(65535 * relief(i, h - 1 - r))));
  const std::string height = (dir / "h16.png").string();
  writePng16(height, w, h, 1, heights);
  const auto exact = [&](int i, int y) {
    const double dx = 0.5 * std::sin(alpha) * std::cos(alpha * i + 0.3) * std::cos(beta * y - 0.2) * (1 + std::cos(beta)) / 2;
    const double dy = -0.5 * std::sin(alpha * i + 0.3) * std::sin(beta) * std::sin(beta * y - 0.2) * (1 + std::cos(alpha)) / 2;
    return glm::dvec3(-scale * dx, -scale * dy, 1);
  };

  struct Run {
    int bits;
    std::string convention;
    NormalConvention decodeAs;
    double boundDeg;
  };
  for (const Run& run : {Run{16, "dx", NormalConvention::DirectX, 0.01}, Run{8, "gl", NormalConvention::OpenGL, 0.5}}) {
    const std::string out = (dir / ("n" + std::to_string(run.bits) + ".png")).string();
    ASSERT_EQ(runNormalmapCmd({"--from-height", height, "-o", out, "--scale", "2.5", "--method", "sobel", "--bits",
                               std::to_string(run.bits), "--convention", run.convention, "--wrap"}),
              0);
    const Image map = readImage(out);
    EXPECT_EQ(map.width, w);
    EXPECT_EQ(map.height, h);
    EXPECT_EQ(map.channels, 3);
    EXPECT_EQ(map.meta.at("cglab.normalmap.source"), height);
    EXPECT_EQ(map.meta.at("cglab.normalmap.scale"), "2.5");
    EXPECT_EQ(map.meta.at("cglab.normalmap.method"), "sobel");
    EXPECT_EQ(map.meta.at("cglab.normalmap.convention"), run.convention);
    EXPECT_EQ(map.meta.at("cglab.normalmap.bits"), std::to_string(run.bits));
    EXPECT_EQ(map.meta.at("cglab.normalmap.wrap"), "u");
    const std::vector<glm::vec3> decoded = decodeNormalMap(map, run.decodeAs);
    for (int r = 1; r + 1 < h; ++r)
      for (int i = 0; i < w; ++i)
        EXPECT_LT(angleDeg(decoded[size_t(r) * w + i], exact(i, h - 1 - r)), run.boundDeg) << "column " << i << " row " << r;
  }
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 3u);  // no temporaries left
}
