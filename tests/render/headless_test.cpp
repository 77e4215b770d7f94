// The headless context: the one the build and the environment ask for.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "tests/support.h"

using namespace cglab;

// EGL's surfaceless platform by default; a hidden GLFW window in a build without EGL (-DCGLAB_HEADLESS=glfw:
// macOS, Windows) or under CGLAB_HEADLESS=glfw, as the suite's run render.on.glfw asks for it under Xvfb
// (tests/CMakeLists.txt), where every other render test then draws through it.
TEST(Headless, DrawsWithTheContextTheBuildAndTheEnvironmentAskFor) {
  const char* asked = std::getenv("CGLAB_HEADLESS");
  const bool glfw = !CGLAB_EGL || (asked && std::string(asked) == "glfw");
  EXPECT_STREQ(Headless::get().backendName(), glfw ? "GLFW" : "EGL");
}
