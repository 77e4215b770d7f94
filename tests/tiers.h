// The environment that makes each GL tier for a child process (`VAR=value ...`, for a shell), Mesa standing in
// for the tiers we cannot have here; tests/CMakeLists.txt defines them once, for these and for its tier runs.
// And how far a tier's picture is GL 4.5's.
#pragma once

#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "common/image/image_io.h"

namespace cglab::test {

inline const std::map<std::string, std::string>& tierEnvironment() {
  static const std::map<std::string, std::string> env = {
      {"4.5", ""}, {"4.1", CGLAB_TIER_ENV_GL41}, {"es3.0", CGLAB_TIER_ENV_ES30}};
  return env;
}

// The share of the pixels of `b` whose every channel is within `bound` of `a`'s: how far a tier's picture is
// the GL 4.5 one. 0 (and a failure) when the two differ in size.
inline double shareWithin(const Image& a, const Image& b, float bound) {
  EXPECT_EQ(a.pixels.size(), b.pixels.size()) << "the pictures differ in size";
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 0;
  const size_t pixels = a.pixels.size() / size_t(a.channels);
  size_t within = 0;
  for (size_t k = 0; k < pixels; ++k) {
    bool same = true;
    for (int c = 0; c < a.channels; ++c) same = same && std::abs(a.pixels[k * a.channels + c] - b.pixels[k * a.channels + c]) <= bound;
    within += same;
  }
  return double(within) / double(pixels);
}

}  // namespace cglab::test
