// The grader's arithmetic without renders: per-pixel verdicts, the credit ramp, TODO markers.
#include <gtest/gtest.h>

#include <cmath>

#include "common/grade/compare.h"
#include "common/params/params.h"

using namespace cglab;
using namespace cglab::grade;

namespace {

// A 10x10 render of a flat grey object facing the camera over the whole frame.
Render flat() {
  Render r;
  r.color = {10, 10, 3, 8, std::vector<float>(300, 0.5f), {}};
  r.normal = {10, 10, 4, 32, {}, {}};
  for (int k = 0; k < 100; ++k) r.normal.pixels.insert(r.normal.pixels.end(), {0, 0, 1, 1});
  return r;
}

void setNormal(Render& r, int k, float x, float y, float z) {
  r.normal.pixels[4 * k] = x, r.normal.pixels[4 * k + 1] = y, r.normal.pixels[4 * k + 2] = z;
}

}  // namespace

TEST(GradeCompare, EachKindOfDifferenceIsCountedOnce) {
  const Render ref = flat();
  Render sub = flat();
  EXPECT_EQ(compare(ref, sub, {}).normalFail, 0u);
  EXPECT_EQ(compare(ref, sub, {}).psnr, kPsnrIdentical);
  const float t = std::tan(2 * float(M_PI) / 180);
  setNormal(sub, 0, t, 0, 1);                         // 2° off, length 1.0006: bent only
  setNormal(sub, 1, 0, 0, 1.01f);                     // right direction, 1 % long
  setNormal(sub, 2, NAN, 0, 1);
  sub.normal.pixels[4 * 3 + 3] = 0;                   // not covered where the reference is
  sub.color.pixels[3 * 4] = 0.5f + 3.0f / 255;        // 3 levels off: over (2 + 0.5)/255
  sub.color.pixels[3 * 5] = 0.5f + 2.0f / 255;        // 2 levels: within
  const Comparison c = compare(ref, sub, {});
  EXPECT_EQ(c.pixels, 100u);
  EXPECT_EQ(c.bent, 1u);
  EXPECT_EQ(c.nonUnit, 1u);
  EXPECT_EQ(c.nonFinite, 1u);
  EXPECT_EQ(c.silhouette, 1u);
  EXPECT_EQ(c.normalFail, 4u);
  EXPECT_EQ(c.colorFail, 1u);
  EXPECT_NEAR(c.maxAngleDeg, 2, 1e-4);
  EXPECT_NEAR(c.maxLength, 1.01, 1e-6);
  EXPECT_TRUE(std::isfinite(c.psnr) && c.psnr < kPsnrIdentical);
}

TEST(GradeCompare, CreditRampsLinearlyBetweenTheThresholds) {
  GradeTest test;
  test.normal = true;  // full credit up to 1 % failing, none from 10 %
  const Render ref = flat();
  for (auto [failing, expected] : {std::pair{1, 1.0}, {5, 5.0 / 9}, {10, 0.0}, {30, 0.0}}) {
    Render sub = flat();
    for (int k = 0; k < failing; ++k) setNormal(sub, k, 1, 0, 0);
    EXPECT_NEAR(credit(compare(ref, sub, test.limits), test), expected, 1e-12) << failing;
  }
  test.color = true;  // and the PSNR: full from 40 dB, none at 25 dB; 0.0316 rms off is 30 dB
  Render sub = flat();
  for (size_t k = 0; k < sub.color.pixels.size(); ++k) sub.color.pixels[k] += std::sqrt(1e-3f) * (k % 2 ? 1 : -1);
  EXPECT_NEAR(compare(ref, sub, test.limits).psnr, 30, 1e-3);
  test.limits.levels = 10;  // every pixel within 10.5 levels: only the PSNR ramp takes credit
  EXPECT_NEAR(credit(compare(ref, sub, test.limits), test), 1.0 / 3, 1e-4);
}

TEST(GradeTodo, MarkersSplitAndMisuseNamesTheLine) {
  const TodoSplit s = splitTodos("a\n  // TODO(x) begin\n  b\n  // TODO(x) end\nc\n", "f.glsl");
  EXPECT_EQ(s.outside, (std::vector<std::string>{"a", "  // TODO(x) begin", "  // TODO(x) end", "c"}));
  EXPECT_EQ(s.regions.at("x"), (std::vector<std::string>{"  b"}));
  for (const char* bad : {"// TODO(x) begin\n", "// TODO(x) end\n", "// TODO(x) begin\n// TODO(y) begin\n",
                          "// TODO(x) begin\n// TODO(x) end\n// TODO(x) begin\n// TODO(x) end\n"}) {
    try {
      splitTodos(bad, "f.glsl");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("f.glsl:"), std::string::npos) << e.what();
    }
  }
}
