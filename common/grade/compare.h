// Reference against submission, pixel by pixel: the shaded colour (share of pixels over (k+0.5)/255, PSNR)
// and the `normal` AOV (angle and length), over the pixels the object covers in either render.
#pragma once

#include <string>

#include "common/grade/assignment.h"
#include "common/image/image_io.h"

namespace cglab::grade {

// What one `cglab render ... --aov normal -o BASE` wrote: BASE.png and BASE.normal.exr (A = coverage).
struct Render {
  Image color, normal;
};
Render loadRender(const std::string& base);

constexpr double kPsnrIdentical = 100;  // dB reported for equal images (their PSNR is infinite)

struct Comparison {
  size_t pixels = 0;                     // covered in the reference or the submission
  size_t colorFail = 0, normalFail = 0;  // pixels failing each comparison
  // why normals failed (a pixel may count in several): coverage differs, NaN/inf, |N| off, direction off
  size_t silhouette = 0, nonFinite = 0, nonUnit = 0, bent = 0;
  double psnr = kPsnrIdentical;          // colour RGB over `pixels`
  double meanAngleDeg = 0, maxAngleDeg = 0;  // where both cover with finite normals
  double minLength = 1, maxLength = 1;       // of the submission's normals there
  double colorShare() const { return pixels ? double(colorFail) / double(pixels) : 0; }
  double normalShare() const { return pixels ? double(normalFail) / double(pixels) : 0; }
};
Comparison compare(const Render& ref, const Render& sub, const Thresholds& t);

// The share of a set's credit (docs/grading.md): 1 with every compared share at or below fullShare and the
// PSNR at or above fullPsnr, 0 at zeroShare or zeroPsnr, linear in between; the lowest of them counts.
double credit(const Comparison& c, const GradeTest& test);

// reference | submission | difference, colour on top and, when the test compares them, normals below
// (N·0.5 + 0.5); difference: black equal, grey within tolerance, red to yellow over it, magenta where the
// silhouette differs, cyan where N is NaN or infinite.
void writeDiffImage(const std::string& path, const Render& ref, const Render& sub, const GradeTest& test);

}  // namespace cglab::grade
