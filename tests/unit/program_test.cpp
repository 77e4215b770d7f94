// Shader programs: #include with file:line errors, hot reload that keeps the last good program, and
// KHR_debug catching GL errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/commands/headless.h"
#include "common/gl/program.h"

using namespace cglab;
namespace fs = std::filesystem;

namespace {

class ProgramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Headless::get();  // a current GL context
    dir = fs::path(CGLAB_TEST_TMP) / "shaders" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir / "common");
    setenv("CGLAB_SHADER_DIR", dir.c_str(), 1);
    write("common/colour.glsl", "vec4 colour() { return vec4(1.0, 0.5, 0.25, 1.0); }\n");
    write("t.vert", "#version 430\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n");
    write("t.frag", "#version 430\n#include \"common/colour.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
  }
  void TearDown() override { unsetenv("CGLAB_SHADER_DIR"); }
  // Writes a file and moves its time forward, so that a rewrite within one clock tick is still seen.
  void write(const std::string& rel, const std::string& text) {
    const fs::path p = dir / rel;
    const bool existed = fs::exists(p);
    const auto before = existed ? fs::last_write_time(p) : fs::file_time_type{};
    std::ofstream(p) << text;
    if (existed) fs::last_write_time(p, before + std::chrono::seconds(1));
  }
  fs::path dir;
};

}  // namespace

TEST_F(ProgramTest, IncludesAndDefinesAreExpanded) {
  gl::Program p({"t.vert", "t.frag"}, "#define UNUSED 1\n");
  ASSERT_TRUE(p.ok()) << p.error();
  std::vector<fs::path> files;
  const std::string src = gl::preprocess(dir / "t.frag", "#define X 3\n", files);
  EXPECT_NE(src.find("vec4 colour()"), std::string::npos);
  EXPECT_NE(src.find("#define X 3"), std::string::npos);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[1], dir / "common/colour.glsl");
}

TEST_F(ProgramTest, ErrorsNameTheFileAndLineEvenInsideAnInclude) {
  write("common/colour.glsl", "vec4 colour() {\n  return vec4(1.0) +;\n}\n");
  gl::Program p({"t.vert", "t.frag"});
  EXPECT_FALSE(p.ok());
  EXPECT_NE(p.error().find((dir / "common/colour.glsl").string() + ":2"), std::string::npos) << p.error();
}

// Semantic errors (an undeclared name) too: Mesa reports those against source string 0 whatever #line says,
// so a #line-numbered include named the top file (procedural_bump.vert:25 for common/ads.glsl:25).
TEST_F(ProgramTest, SemanticErrorsNameTheIncludedFileToo) {
  write("common/colour.glsl", "vec4 colour() {\n  return vec4(undeclaredName);\n}\n");
  gl::Program p({"t.vert", "t.frag"}, "#define A 1\n#define B 2\n");
  EXPECT_FALSE(p.ok());
  EXPECT_NE(p.error().find((dir / "common/colour.glsl").string() + ":2"), std::string::npos) << p.error();
  EXPECT_EQ(p.error().find((dir / "t.frag").string() + ":"), std::string::npos) << p.error();
  // and in the top file below the include and the generated #defines, its own line
  write("common/colour.glsl", "vec4 colour() { return vec4(1.0); }\n");
  write("t.frag", "#version 430\n#include \"common/colour.glsl\"\nout vec4 c;\n\nvoid main() { c = colour() * alsoUndeclared; }\n");
  gl::Program q({"t.vert", "t.frag"}, "#define A 1\n#define B 2\n");
  EXPECT_FALSE(q.ok());
  EXPECT_NE(q.error().find((dir / "t.frag").string() + ":5"), std::string::npos) << q.error();
}

// The case, in the real shaders: an error on line 25 of common/ads.glsl, included by 10.1's stages.
TEST(ShaderErrors, AnErrorInCommonAdsNamesCommonAds) {
  Headless::get();
  const fs::path dir = fs::path(CGLAB_TEST_TMP) / "shaders-ads";
  fs::remove_all(dir);
  fs::copy(fs::path(CGLAB_SOURCE_DIR) / "shaders", dir, fs::copy_options::recursive);
  std::ifstream in(dir / "common/ads.glsl");
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 25) {
      ASSERT_NE(line.find("max(cosTheta, 0.0)"), std::string::npos) << line;
      line.replace(line.find("max(cosTheta, 0.0)"), 18, "max(cosThetaX, 0.0)");
    }
    text += line + "\n";
  }
  in.close();
  std::ofstream(dir / "common/ads.glsl") << text;
  setenv("CGLAB_SHADER_DIR", dir.c_str(), 1);
  gl::Program p({"10_surface_detail/procedural_bump.vert", "10_surface_detail/procedural_bump.frag"});
  unsetenv("CGLAB_SHADER_DIR");
  EXPECT_FALSE(p.ok());
  EXPECT_EQ(p.error().rfind((dir / "common/ads.glsl").string() + ":25: error: `cosThetaX' undeclared", 0), 0u) << p.error();
}

TEST_F(ProgramTest, MissingIncludeIsReported) {
  write("t.frag", "#version 430\n#include \"common/nothere.glsl\"\nvoid main() {}\n");
  gl::Program p({"t.vert", "t.frag"});
  EXPECT_FALSE(p.ok());
  EXPECT_NE(p.error().find("t.frag:2: #include \"common/nothere.glsl\" not found"), std::string::npos) << p.error();
}

TEST_F(ProgramTest, HotReloadKeepsTheLastGoodProgram) {
  gl::Program p({"t.vert", "t.frag"});
  ASSERT_TRUE(p.ok());
  const GLuint good = p.id();
  EXPECT_FALSE(p.reloadIfChanged());  // nothing changed on disk

  write("t.frag", "#version 430\nout vec4 c;\nvoid main() { c = vec4(undeclared); }\n");
  EXPECT_FALSE(p.reloadIfChanged());
  EXPECT_EQ(p.id(), good);  // still running the last good one
  EXPECT_NE(p.error().find((dir / "t.frag").string() + ":3"), std::string::npos) << p.error();

  write("common/colour.glsl", "vec4 colour() { return vec4(0.0); }\n");  // an include changes too
  write("t.frag", "#version 430\n#include \"common/colour.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
  EXPECT_TRUE(p.reloadIfChanged());
  EXPECT_TRUE(p.error().empty());
  EXPECT_NE(p.id(), good);
  write("common/colour.glsl", "vec4 colour() { return vec4(0.5); }\n");
  EXPECT_TRUE(p.reloadIfChanged());  // the included file is watched
}

TEST(GlDebug, KhrDebugCatchesGlErrors) {
  Headless::get();
  const int before = gl::debugErrorCount();
  glEnable(GL_TEXTURE_2D);  // not a core-profile capability: GL_INVALID_ENUM
  EXPECT_EQ(gl::debugErrorCount(), before + 1);
  EXPECT_FALSE(gl::lastDebugError().empty());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));  // what renders check after each pass (common/gl/errors.h)
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
