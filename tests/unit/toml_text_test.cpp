// TOML text checked before toml++ parses it (common/lesson/toml_text.h): the inputs the fuzz targets found,
// which made Debian's toml++ 3.3.0 reach __builtin_unreachable, are bad input with a line; our own files,
// with non-ASCII text in strings and comments, still load.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/commands/figure.h"
#include "common/lesson/toml_text.h"
#include "common/grade/assignment.h"
#include "common/params/params.h"

using namespace cglab;

namespace {

std::string messageOf(const std::string& text) {
  try {
    checkTomlText(text, "t.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(TomlText, NonAsciiWhereTomlxxAsksAboutWhitespaceIsRefusedWithItsLine) {
  EXPECT_NE(messageOf("a = 1\n\xC2\xB7 = 2\n").find("t.toml:2: a non-ASCII character outside a string"), std::string::npos);
  EXPECT_NE(messageOf("[figure]\n\"\xCE\xB8\" = 1\n").find("t.toml:2: a non-ASCII character in a key"), std::string::npos);
  EXPECT_NE(messageOf("[\"\xCE\xB8\"]\n").find("in a key"), std::string::npos);
  EXPECT_NE(messageOf("a = \"\"\"x\\\n   \xCE\xB8\"\"\"\n").find("right after a backslash"), std::string::npos);
  EXPECT_NE(messageOf("a = \"x\\\xCE\xB8\"\n").find("right after a backslash"), std::string::npos);
  // what TOML allows: non-ASCII in string values and comments, a BOM, escaped quotes
  EXPECT_EQ(messageOf("\xEF\xBB\xBF# \xCE\xB8 comment\na = \"N + a\xC2\xB7sin(b\xC2\xB7P)\"\nb = 'x\xC2\xB0'\n"
                      "c = \"\"\"two\nlines \xCE\xB8\"\"\"\nd = \"q\\\"\xCE\xB8\"\n"), "");
}

// The inputs the fuzz targets found (kept as seeds in tests/fuzz/corpus/): refused before toml++ parses.
// toml++ 3.3.0 reaches __builtin_unreachable asking whether U+00A1..U+0499 or U+FBA6..U+FEFE is whitespace,
// which it does outside strings: there, and in a bare value, which toml++ reads on through quotes and brackets
// (`id = 76.1spit"…`, `id = 0._['…`), a non-ASCII character is refused before toml++ sees it.
TEST(TomlText, TheFuzzersFindingsAreBadInput) {
  for (const std::string file : {"figures_toml/crash-unreachable-whitespace", "assignment_toml/crash-unreachable-whitespace",
                                 "figures_toml/crash-unreachable-whitespace-after-a-bare-value",
                                 "figures_toml/crash-unreachable-whitespace-after-a-bracket-in-a-bare-value"}) {
    SCOPED_TRACE(file);
    const std::string text = slurp(std::string(CGLAB_SOURCE_DIR) + "/tests/fuzz/corpus/" + file);
    ASSERT_FALSE(text.empty());
    EXPECT_NE(messageOf(text).find("non-ASCII"), std::string::npos) << messageOf(text);
  }
  EXPECT_EQ(messageOf("a = \"°\"\nb = [\"×\", 'é', 1]\nm = [\n  \"×\",\n  2,\n]\nn = [[1, \"·\"], [\"°\", 2]]\n"
                      "\"c\" = { d = \"·\", e = 1 }\n[t.\"u\"]\nv = 1979-05-27T07:32:00Z # ×\n[[f]]\nw = true\n"),
            "")
      << "values may hold them";
  EXPECT_THROW(readManifestText(slurp(CGLAB_SOURCE_DIR "/tests/fuzz/corpus/figures_toml/crash-unreachable-whitespace"), "f.toml"),
               InputError);
}

TEST(TomlText, OurOwnFilesPass) {
  for (const char* f : {"/slides/figures.toml", "/assignments/bump/assignment.toml", "/assignments/moon/assignment.toml",
                        "/assignments/normal_map/assignment.toml", "/assignments/displacement/assignment.toml",
                        "/assignments/pom/assignment.toml"})
    EXPECT_EQ(messageOf(slurp(std::string(CGLAB_SOURCE_DIR) + f)), "") << f;
}
