// The command line as users call it: a child process, its exit status, its one-line messages, and the
// files it leaves (or, on bad input, does not leave).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "common/grade/assignment.h"
#include "common/i18n/text.h"
#include "common/image/image_io.h"
#include "tests/huge_png.h"
#include "tests/tiers.h"

using namespace cglab;
namespace fs = std::filesystem;

namespace {

struct Result {
  int status;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Each test has its own folder: CTest runs them in parallel.
fs::path testDir() {
  return fs::path(CGLAB_TEST_TMP) / "cli" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

Result runOnce(const std::string& args, const std::string& env) {
  fs::create_directories(testDir() / "log");
  const std::string cmd = env + " " CGLAB_BINARY " " + args + " > " + (testDir() / "log/stdout").string() + " 2> " +
                          (testDir() / "log/stderr").string();
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(testDir() / "log/stdout"), slurp(testDir() / "log/stderr")};
}

// Why a line printed under --lang zh is not Chinese: it has no Chinese character, or three English words in a
// row once what is not our wording is taken out (quoted values, what a third party said in parentheses, the
// cglab commands it names); "" when it reads in Chinese.
std::string notChinese(const std::string& line) {
  const bool han = std::find_if(line.begin(), line.end(), [](char c) {  // U+4E00..U+9FFF: lead bytes E4..E9
                    return (unsigned char)c >= 0xe4 && (unsigned char)c <= 0xe9;
                  }) != line.end();
  if (!han) return "no Chinese character";
  const std::string ours = std::regex_replace(
      line, std::regex("^cglab: |'[^']*'|\"[^\"]*\"|\\(.*?\\)|（.*?）|cglab( [a-z][a-z_]*)+"), " ");
  std::smatch m;
  if (std::regex_search(ours, m, std::regex("(^|[ ,;:])([A-Za-z]+ [A-Za-z]+ [A-Za-z]+)($|[ ,;:.])")))
    return "English left: '" + m[2].str() + "'";
  return "";
}

// Runs `cglab ARGS` (shell words) with optional environment assignments in front. Where it fails, it runs again
// under --lang zh, and each `cglab:` line must then read in Chinese (#24): every message the CLI tests provoke.
Result runCglab(const std::string& args, const std::string& env = "") {
  const Result r = runOnce(args, env);
  if (r.status == 0 || r.err.find("cglab: ") == std::string::npos || args.find("--lang") != std::string::npos ||
      env.find("LANG") != std::string::npos)
    return r;
  const Result zh = runOnce("--lang zh " + args, env);
  EXPECT_EQ(zh.status, r.status) << "under --lang zh: " << args;
  std::istringstream lines(zh.err);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("cglab: ", 0) == 0)
      if (const std::string why = notChinese(line); !why.empty())
        ADD_FAILURE() << "cglab --lang zh " << args << "\n  " << line << "\n  " << why;
  return r;
}

size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

// A PNG's tEXt chunks read from its bytes, not through OpenImageIO: after the 8-byte signature, chunks of a
// big-endian length, a type, the data (keyword, NUL, text) and a CRC.
Metadata pngText(const std::string& path) {
  const std::string b = slurp(path);
  EXPECT_EQ(b.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)), 0) << path;
  Metadata text;
  for (size_t at = 8; at + 12 <= b.size();) {
    uint32_t n = 0;
    for (int k = 0; k < 4; ++k) n = n << 8 | (unsigned char)b[at + k];
    if (b.compare(at + 4, 4, "tEXt") == 0) {
      const std::string data = b.substr(at + 8, n);
      text[data.substr(0, data.find('\0'))] = data.substr(data.find('\0') + 1);
    }
    at += 12 + size_t(n);
  }
  return text;
}

}  // namespace

TEST(Cli, ListsTheSteps) {
  const Result r = runCglab("list");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("10.1"), std::string::npos);
  EXPECT_NE(r.out.find("procedural_bump"), std::string::npos);
}

TEST(Cli, ParamsJsonIsTheDeclaration) {
  const Result r = runCglab("params 10.1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  bool sawA = false, sawVariant = false;
  for (const auto& p : j) {
    for (const char* k : {"name", "type", "default", "min", "max", "unit", "doc"}) ASSERT_TRUE(p.contains(k)) << p;
    if (p["name"] == "a") {
      sawA = true;
      EXPECT_EQ(p["default"], 0.25);
      EXPECT_EQ(p["min"], -2.0);
    }
    if (p["name"] == "variant") {
      sawVariant = true;
      EXPECT_EQ(p["choices"], (nlohmann::json{"lecture", "surface_gradient"}));
    }
  }
  EXPECT_TRUE(sawA && sawVariant);
  EXPECT_EQ(runCglab("params procedural_bump --json").out, r.out);  // by slug too
}

// Both languages in the JSON, whatever the language shown: display names, the doc's Chinese, each choice's
// name and meaning; --lang zh shows the table and the errors in Chinese, a language we lack is bad input.
TEST(Cli, ParamsCarryBothLanguagesAndLangChoosesOne) {
  const auto j = nlohmann::json::parse(runCglab("params 10.1 --json").out);
  EXPECT_EQ(nlohmann::json::parse(runCglab("--lang zh params 10.1 --json").out), j);
  for (const auto& p : j) {
    ASSERT_TRUE(p.contains("label") && p.contains("doc_zh")) << p;
    EXPECT_FALSE(p["label"]["en"].get<std::string>().empty() || p["label"]["zh"].get<std::string>().empty()) << p;
    if (p.contains("choices")) {
      ASSERT_EQ(p["choice_text"].size(), p["choices"].size()) << p;
    }
  }
  EXPECT_EQ(j[0]["label"]["zh"], "凸起高度");
  const Result zh = runCglab("params 10.1 --lang zh");
  EXPECT_NE(zh.out.find("凸起高度"), std::string::npos) << zh.out;
  const Result bad = runCglab("render 10.1 --set a=9 -o x --lang zh");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("参数 'a'"), std::string::npos) << bad.err;
  const Result french = runCglab("--lang fr list");
  EXPECT_EQ(french.status, 2);
  EXPECT_NE(french.err.find("--lang 'fr': give zh"), std::string::npos) << french.err;
}

// Every kind of bad input: exit 2, one line on stderr naming the thing and the fix, and no file.
TEST(Cli, BadInputExitsTwoWithOneLineAndNoFile) {
  struct Case {
    std::string args, mustContain;
  };
  const std::string out = (testDir() / "bad").string();
  const Case cases[] = {
      {"render 10.1 --set a=3 -o " + out, "parameter 'a': out of range: '3'; give float [-2, 2]"},
      {"render 10.1 --set a=nan -o " + out, "'a': not a finite number: 'nan'"},
      {"render 10.1 --set a=inf -o " + out, "'a': not a finite number: 'inf'"},
      {"render 10.1 --set b=-1 -o " + out, "[0, 1e+06]"},
      {"render 10.1 --set b=fast -o " + out, "'b': not a number: 'fast'"},
      {"render 10.1 --set variant=flat -o " + out, "one of lecture|surface_gradient"},
      {"render 10.1 --set prec=2.5 -o " + out, "'prec': not an integer"},
      {"render 10.1 --set light_pos=1,2 -o " + out, "three comma-separated numbers"},
      {"render 10.1 --set height=1 -o " + out, "unknown parameter 'height'"},
      {"render 10.1 --set a -o " + out, "expected name=value"},
      {"render 10.1 --size 0x10 -o " + out, "--size '0x10'"},
      {"render 10.1 --size big -o " + out, "WIDTHxHEIGHT"},
      {"render 10.1 --size 10 -o " + out, "--size '10': give WIDTHxHEIGHT, each 1..16384"},
      {"render 10.4 --frames 0 -o " + out, "--frames '0': give a whole number of frames, 1..1000000"},
      {"render 10.4 --frames 1000001 -o " + out, "--frames '1000001': give a whole number of frames, 1..1000000"},
      {"render 10.4 --frames 2 --dt 0 -o " + out, "--dt '0': give a positive time step in seconds"},
      {"run 10.1 --seconds -1", "--seconds '-1': give how long the window stays open"},
      {"run 10.1 --seconds inf", "--seconds 'inf': give how long the window stays open"},
      {"grade bump sub --time-limit 700", "--time-limit '700': give seconds per render, 0 < S <= 600"},
      {"assignment check bump --time-limit 0", "--time-limit '0': give seconds per render, 0 < S <= 600"},
      {"render 10.1 --aov tangent -o " + out, "--aov tangent: step 10.1 does not write it"},
      {"render 10.1 --aov shiny -o " + out, "does not write it"},
      {"render 10.1", "no output given; add -o PATH"},
      {"render 10.1 -o " + (testDir() / "nowhere" / "x").string(), "does not exist; create it"},
      {"render 99.9 -o " + out, "unknown step '99.9'"},
      {"render 10.1 --frobnicate -o " + out, "unknown option '--frobnicate'"},
      {"render 10.1 --set", "--set needs a value"},
      {"render --from " + (testDir() / "missing.png").string() + " -o " + out, "does not exist"},
      {"params", "takes one step"},
      {"frobnicate", "unknown command 'frobnicate'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    fs::remove(out + ".png");
    const Result r = runCglab(c.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(c.mustContain), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out + ".png"));
  }
  for (const auto& e : fs::directory_iterator(testDir()))  // no temporary left behind either
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Cli, NotAnImageIsABadInput) {
  std::ofstream(testDir() / "corrupt.png") << "this is not a png";
  const Result r = runCglab("render --from " + (testDir() / "corrupt.png").string() + " -o " + (testDir() / "x").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("corrupt.png"), std::string::npos) << r.err;
}

TEST(Cli, BrokenShaderNamesFileAndLineAndWritesNothing) {
  const fs::path shaders = testDir() / "shaders";
  fs::remove_all(shaders);
  fs::create_directories(testDir());
  fs::copy(fs::path(CGLAB_SOURCE_DIR) / "shaders", shaders, fs::copy_options::recursive);
  const fs::path frag = shaders / "10_surface_detail/procedural_bump.frag";
  std::string src = slurp(frag);
  src.replace(src.find("N = safeNormalize(N, geoN);"), 27, "N = safeNormalize(N, geoN)");  // a missing ;
  std::ofstream(frag) << src;
  const std::string out = (testDir() / "broken").string();
  const Result r = runCglab("render 10.1 -o " + out, "CGLAB_SHADER_DIR=" + shaders.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("shader does not compile: " + frag.string() + ":"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + ".png"));
}

TEST(Cli, RenderWritesPngWithMetadataAndEveryAov) {
  const std::string out = (testDir() / "fig").string();
  const Result r = runCglab("render 10.1 --set a=0.4 --set object=sphere --size 64x48 --aov normal,geonormal,position,eyepos -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const Metadata m = pngText(out + ".png"), read = readMetadata(out + ".png");
  for (const auto& [k, v] : m) EXPECT_EQ(read.count(k) ? read.at(k) : "(not read)", v) << k;
  EXPECT_EQ(m.at("cglab.step"), "10.1");
  EXPECT_EQ(m.at("cglab.size"), "64x48");
  EXPECT_EQ(m.at("cglab.param.a"), "0.4");
  EXPECT_EQ(m.at("cglab.param.object"), "sphere");
  EXPECT_EQ(m.at("cglab.param.b"), "100");
  EXPECT_NE(m.at("cglab.renderer").find("OpenGL"), std::string::npos);
  EXPECT_EQ(m.at("cglab.version"), CGLAB_VERSION);
  for (const char* aov : {"normal", "geonormal", "position", "eyepos"}) {
    const Image img = readImage(out + "." + aov + ".exr");
    EXPECT_EQ(img.channels, 4) << aov;
    EXPECT_EQ(img.width, 64);
  }
}

// The parameters read back from a PNG re-render the same image, bit for bit: through --set and --from. The
// reference is the first render, as the property is reproduction (no image independent of the renderer
// exists); the parameters are the texts given, and a render without them differs, so they are not ignored.
TEST(Cli, MetadataRoundTripIsBitExact) {
  const std::string first = (testDir() / "first").string(), viaSet = (testDir() / "viaset").string(),
                    viaFrom = (testDir() / "viafrom").string(), plain = (testDir() / "plain").string();
  ASSERT_EQ(runCglab("render 10.1 --set a=-0.3 --set b=37.5 --set cam_yaw=20 --set variant=surface_gradient "
                  "--size 96x64 -o " + first).status, 0);
  const Metadata m = readMetadata(first + ".png");
  EXPECT_EQ(m.at("cglab.param.a"), "-0.3");
  EXPECT_EQ(m.at("cglab.param.b"), "37.5");
  EXPECT_EQ(m.at("cglab.param.cam_yaw"), "20");
  std::string sets;
  for (const auto& [k, v] : m)
    if (k.rfind("cglab.param.", 0) == 0) sets += " --set '" + k.substr(12) + "=" + v + "'";
  ASSERT_EQ(runCglab("render 10.1 --size 96x64" + sets + " -o " + viaSet).status, 0);
  ASSERT_EQ(runCglab("render --from " + first + ".png -o " + viaFrom).status, 0);
  ASSERT_EQ(runCglab("render 10.1 --size 96x64 -o " + plain).status, 0);
  const Image a = readImage(first + ".png"), b = readImage(viaSet + ".png"), c = readImage(viaFrom + ".png");
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(a.pixels, c.pixels);
  EXPECT_NE(a.pixels, readImage(plain + ".png").pixels);
  EXPECT_EQ(c.meta.at("cglab.param.variant"), "surface_gradient");
}

TEST(Cli, NormalmapAndTangentsToolsWorkAndRefuseBadInput) {
  fs::remove_all(testDir());  // a file left by an earlier run would hide a missing one
  fs::create_directories(testDir());
  const std::string dir = testDir().string();
  const Result bad = runCglab("normalmap --from-height " + dir + "/none.png -o " + dir + "/n.png");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(lines(bad.err), 1u) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/n.png"));
  // a 16-bit ramp in, a normal map out, its metadata naming the method
  Image ramp;
  std::vector<std::uint16_t> px;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) px.push_back(std::uint16_t(x * 65535 / 15));
  writePng16(dir + "/ramp.png", 16, 8, 1, px);
  const Result ok = runCglab("normalmap --from-height " + dir + "/ramp.png --method sobel -o " + dir + "/n.png");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(readMetadata(dir + "/n.png").at("cglab.normalmap.method"), "sobel");

  std::ofstream(dir + "/tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
  const Result t = runCglab("tangents " + dir + "/tri.obj --json");
  ASSERT_EQ(t.status, 0) << t.err;
  const auto j = nlohmann::json::parse(t.out);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["tangent"], (nlohmann::json{1.0, 0.0, 0.0, 1.0}));  // glTF's w: B = w·cross(N, T)
  const Result missing = runCglab("tangents " + dir + "/none.obj");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(lines(missing.err), 1u) << missing.err;
}

// Images that cannot be what the parameter needs, or are too large to read: exit 2, one line, no file.
TEST(Cli, BadImagesExitTwoAndWriteNothing) {
  fs::create_directories(testDir());
  const std::string dir = testDir().string(), out = dir + "/out";
  writePng(dir + "/grey.png", 8, 8, 1, std::vector<unsigned char>(64, 128));
  const std::string huge = test::hugePng(30000, 30000);
  const std::pair<std::string, std::string> cases[] = {
      {"render 10.2 --set normal_map=" + dir + "/grey.png -o " + out, "one-channel image is not a normal map"},
      {"render 10.2 --set normal_map=" + huge + " -o " + out, "30000x30000 px"},
      {"render 10.5 --set heightmap=" + huge + " -o " + out, "scale it down"},
      {"normalmap --from-height " + huge + " -o " + out + ".png", "scale it down"},
  };
  for (const auto& [args, mustContain] : cases) {
    SCOPED_TRACE(args);
    const Result r = runCglab(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(mustContain), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out + ".png"));
  }
}

// A GL error in a pass fails the render (exit 1, nothing written) instead of writing what the GL left. The
// error here is one a student's shader can cause: `a` declared int while the step uploads it as a float
// (glProgramUniform1f on an int uniform is GL_INVALID_OPERATION), which compiles and links.
TEST(Cli, GlErrorFailsTheRenderAndWritesNothing) {
  const fs::path shaders = testDir() / "shaders";
  fs::remove_all(shaders);
  fs::create_directories(testDir());
  fs::copy(fs::path(CGLAB_SOURCE_DIR) / "shaders", shaders, fs::copy_options::recursive);
  const fs::path frag = shaders / "10_surface_detail/procedural_bump.frag";
  std::string src = slurp(frag);
  const std::string decl = "uniform float a;";
  ASSERT_NE(src.find(decl), std::string::npos);
  src.replace(src.find(decl), decl.size(), "uniform int a;  ");
  std::ofstream(frag) << src;
  const std::string out = (testDir() / "glerror").string();
  for (const std::string& args : {"render 10.1 --size 32x24 -o " + out, "render 10.1 --size 32x24 --aov normal -o " + out}) {
    SCOPED_TRACE(args);
    const Result r = runCglab(args, "CGLAB_SHADER_DIR=" + shaders.string());
    EXPECT_EQ(r.status, 1);
    // one line from cglab; a debug context (while the default paths still make one) adds its own "GL error:"
    std::istringstream err(r.err);
    std::vector<std::string> said;
    for (std::string l; std::getline(err, l);) said.push_back(l);
    ASSERT_FALSE(said.empty());
    EXPECT_EQ(said.back().rfind("cglab: internal error: GL_INVALID_OPERATION in the colour pass of step 10.1", 0), 0u) << r.err;
    for (size_t k = 0; k + 1 < said.size(); ++k) EXPECT_EQ(said[k].rfind("GL error: ", 0), 0u) << r.err;
    for (const auto& e : fs::directory_iterator(testDir())) EXPECT_TRUE(e.is_directory()) << e.path() << " was written";
  }
}

// A sequence is validated before its first frame: the last frame's time, the filmstrip's size. Failing
// anywhere, it leaves no frame behind.
TEST(Cli, FailedSequenceLeavesNothing) {
  fs::remove_all(testDir());
  fs::create_directories(testDir());
  const std::string out = (testDir() / "seq").string();
  const std::pair<std::string, std::string> cases[] = {
      // 10.4's time is 0..3600 s: frames 0 and 1 fit, frame 2 (4000 s) does not
      {"render 10.4 --size 32x24 --frames 3 --dt 2000 -o " + out, "the last frame's time 4000 s is outside time [0, 3600]"},
      {"render 10.4 --size 32x24 --frames 200 --dt 20 -o " + out, "the last frame's time 3980 s"},
      // six 4000-px frames side by side: 24020 px, over 16384
      {"render 10.4 --size 4000x8 --frames 6 --filmstrip -o " + out, "filmstrip: 24020x8 px is too large"},
  };
  for (const auto& [args, mustContain] : cases) {
    SCOPED_TRACE(args);
    const Result r = runCglab(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(mustContain), std::string::npos) << r.err;
    for (const auto& e : fs::directory_iterator(testDir())) EXPECT_TRUE(e.is_directory()) << e.path() << " was left";
  }
  // the same frames within range are written, every one of them
  const Result ok = runCglab("render 10.4 --size 32x24 --frames 2 --dt 2000 -o " + out);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(out + ".0001.png"));
  EXPECT_EQ(readMetadata(out + ".0001.png").at("cglab.param.time"), "2000");
}

// glTF files, from Debian's assimp-testmodels: a real one lists every corner, broken ones are exit 2.
TEST(Cli, TangentsReadsGltfAndRejectsBrokenOnes) {
  const std::string models = "/usr/share/assimp/models/glTF2/";
  ASSERT_TRUE(std::filesystem::exists(models)) << "install assimp-testmodels (./cglab installs it)";
  const Result box = runCglab("tangents " + models + "BoxTextured-glTF-Binary/BoxTextured.glb --json");
  ASSERT_EQ(box.status, 0) << box.err;
  EXPECT_EQ(nlohmann::json::parse(box.out).size(), 36u);  // 12 triangles
  const Result range = runCglab("tangents " + models + "IndexOutOfRange/IndexOutOfRange.gltf");
  EXPECT_EQ(range.status, 2);
  EXPECT_EQ(lines(range.err), 1u) << range.err;
  EXPECT_NE(range.err.find("IndexOutOfRange.gltf"), std::string::npos) << range.err;
}

// `cglab --help` lists every command; every command and subcommand answers --help and -h with its options
// and their meaning, on stdout, exit 0, and does nothing else (no render, no test run, no file).
TEST(Cli, EveryCommandAnswersHelpWithItsOptions) {
  const Result top = runCglab("--help");
  EXPECT_EQ(top.status, 0) << top.err;
  for (const char* cmd : {"list", "params", "run", "render", "export", "slides", "bench", "normalmap", "tangents", "grade",
                          "assignment", "test", "--lang"})
    EXPECT_NE(top.out.find(cmd), std::string::npos) << cmd << " missing from\n" << top.out;
  const std::pair<std::string, std::vector<std::string>> commands[] = {
      {"list", {}},
      {"params", {"--json"}},
      {"run", {"--set", "--frames", "--screenshot", "--seconds", "--frame-log", "--panel-log", "--fresh", "--debug"}},
      {"render", {"--set", "--output", "--size", "--aov", "--frames", "--dt", "--filmstrip", "--mp4", "--from"}},
      {"export", {"--output"}},
      {"slides", {"--output"}},
      {"bench", {"--output", "--json"}},
      {"normalmap", {"--from-height", "--output", "--scale", "--method", "--bits", "--convention", "--wrap"}},
      {"tangents", {"--json"}},
      {"grade", {"--output", "--time-limit"}},
      {"assignment", {"list", "make", "solution", "variant", "check"}},
      {"assignment make", {"--output"}},
      {"assignment variant", {"--output"}},
      {"assignment check", {"--time-limit"}},
      {"test", {}},
  };
  fs::create_directories(testDir());
  for (const auto& [cmd, options] : commands)
    for (const char* help : {"--help", "-h"}) {
      SCOPED_TRACE(cmd + " " + help);
      const Result r = runCglab("--lang en " + cmd + " " + help + " -o " + (testDir() / "written").string());
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(r.err, "");
      EXPECT_NE(r.out.find("Usage: cglab " + cmd), std::string::npos) << r.out;
      EXPECT_NE(r.out.find("--help"), std::string::npos) << r.out;
      for (const auto& o : options) EXPECT_NE(r.out.find(o), std::string::npos) << o << " missing from\n" << r.out;
      EXPECT_FALSE(fs::exists(testDir() / "written"));
    }
}

// An unknown option or an option without its value: exit 2, one line on stderr, `cglab: ` first, naming the
// option and pointing to the command's --help; nothing run, nothing written.
TEST(Cli, UnknownOptionOrMissingValueExitsTwoNamingIt) {
  fs::create_directories(testDir());
  const std::string out = (testDir() / "out").string();
  struct Case {
    std::string args, option, help;
  };
  const Case cases[] = {
      {"list --frobnicate", "unknown option '--frobnicate'", "cglab list --help"},
      {"params 10.1 --frobnicate", "unknown option '--frobnicate'", "cglab params --help"},
      {"run 10.1 --frobnicate", "unknown option '--frobnicate'", "cglab run --help"},
      {"render 10.1 -x -o " + out, "unknown option '-x'", "cglab render --help"},
      {"export slides/figures.toml --frobnicate", "unknown option '--frobnicate'", "cglab export --help"},
      {"slides --frobnicate", "unknown option '--frobnicate'", "cglab slides --help"},
      {"bench --frobnicate", "unknown option '--frobnicate'", "cglab bench --help"},
      {"normalmap --frobnicate", "unknown option '--frobnicate'", "cglab normalmap --help"},
      {"tangents x.obj --frobnicate", "unknown option '--frobnicate'", "cglab tangents --help"},
      {"grade bump sub --frobnicate", "unknown option '--frobnicate'", "cglab grade --help"},
      {"assignment make bump --frobnicate", "unknown option '--frobnicate'", "cglab assignment --help"},
      {"test --frobnicate", "unknown option '--frobnicate'", "cglab test --help"},
      {"render 10.1 -o", "--output needs a value", "cglab render --help"},
      {"render 10.1 --size", "--size needs a value", "cglab render --help"},
      {"run 10.1 --frames", "--frames needs a value", "cglab run --help"},
      {"bench 10.1 -o", "--output needs a value", "cglab bench --help"},
      {"export slides/figures.toml -o", "--output needs a value", "cglab export --help"},
      {"normalmap --from-height", "--from-height needs a value", "cglab normalmap --help"},
      {"grade bump sub --time-limit", "--time-limit needs a value", "cglab grade --help"},
      {"assignment check bump --time-limit", "--time-limit needs a value", "cglab assignment --help"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const Result r = runCglab(c.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("cglab: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.help), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
  for (const auto& e : fs::directory_iterator(testDir())) EXPECT_TRUE(e.is_directory()) << e.path() << " was written";
}

// --json is a flag wherever it is offered, the same in every command: JSON on stdout instead of the table,
// whatever comes after it.
TEST(Cli, JsonIsAFlagThatPrintsJsonInsteadOfTheTable) {
  fs::create_directories(testDir());
  std::ofstream(testDir() / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
  const std::string mesh = (testDir() / "tri.obj").string();
  for (const std::string& args : {std::string("params --json 10.1"), "tangents --json " + mesh, std::string("bench --json 10.2")}) {
    SCOPED_TRACE(args);
    const Result r = runCglab(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);  // all of stdout, no table around it
    EXPECT_FALSE(j.empty()) << r.out;
  }
  // bench -o FILE writes the same series, and prints its tables
  const std::string series = (testDir() / "series.json").string();
  const Result tables = runCglab("bench 10.2 -o " + series);
  ASSERT_EQ(tables.status, 0) << tables.err;
  EXPECT_NE(tables.out.find("GL renderer"), std::string::npos) << tables.out;
  EXPECT_FALSE(nlohmann::json::parse(slurp(series)).empty());
}

// `cglab bench grade` grades three submissions of every assignment, each with a fresh grader: the reference
// solution gets full marks, its first mutant of variants.toml less, a copy that does not compile nothing.
TEST(Cli, BenchGradeGradesEveryAssignmentsSolutionMutantAndBrokenCopy) {
  const Result r = runCglab("bench grade");
  ASSERT_EQ(r.status, 0) << r.err;
  std::map<std::string, std::map<std::string, double>> scores;  // assignment -> submission kind -> score
  std::istringstream in(r.out);
  std::string id;
  for (std::string line; std::getline(in, line);) {
    const size_t bar = line.find(" | ");
    if (bar == std::string::npos || line.rfind("assignment", 0) == 0) continue;
    if (line[0] != ' ') id = line.substr(0, line.find(' '));
    std::istringstream row(line.substr(bar + 3));
    std::string kind;
    row >> kind;
    std::string word;  // the mutant's id, or "error"
    if (kind == "mutant" || kind == "compile") row >> word;
    double score = -1;
    row >> score;
    scores[id][kind] = score;
  }
  for (const auto& a : grade::assignmentIds()) {
    SCOPED_TRACE(a);
    ASSERT_EQ(scores[a].size(), 3u) << r.out;
    EXPECT_DOUBLE_EQ(scores[a]["solution"], 100);
    EXPECT_GE(scores[a]["mutant"], 0);
    EXPECT_LT(scores[a]["mutant"], 100);
    EXPECT_DOUBLE_EQ(scores[a]["compile"], 0);
  }
}

// `cglab params` keeps its columns in a terminal in both languages: on every row the type column and the
// meaning (the last) begin at the same display column, a Chinese character counted as two (displayWidth).
TEST(Cli, ParamsColumnsLineUpInBothLanguages) {
  for (const char* step : {"10.1", "10.2", "10.3", "10.4", "10.5", "10.6"})
    for (const char* lang : {"en", "zh"}) {
      SCOPED_TRACE(std::string(step) + " " + lang);
      const Result r = runCglab(std::string("--lang ") + lang + " params " + step);
      const auto decls = nlohmann::json::parse(runCglab(std::string("params ") + step + " --json").out);
      ASSERT_EQ(r.status, 0) << r.err;
      std::istringstream in(r.out);
      std::set<size_t> typeAt, meaningAt;
      size_t k = 0;
      for (std::string line; std::getline(in, line); ++k) {
        ASSERT_LT(k, decls.size()) << line;
        const auto& d = decls[k];
        const std::string label = d.contains("label") ? d["label"][lang].get<std::string>() : d["name"].get<std::string>();
        const std::string doc = std::string(lang) == "zh" && d.contains("doc_zh") ? d["doc_zh"] : d["doc"];
        const size_t type = line.find(" " + d["type"].get<std::string>() + " ", line.find(label) + label.size());
        ASSERT_NE(type, std::string::npos) << line;
        ASSERT_TRUE(line.size() >= doc.size() && line.compare(line.size() - doc.size(), doc.size(), doc) == 0) << line;
        typeAt.insert(displayWidth(line.substr(0, line.find_first_not_of(' ', type))));
        meaningAt.insert(displayWidth(line.substr(0, line.size() - doc.size())));
      }
      EXPECT_EQ(k, decls.size());
      EXPECT_EQ(typeAt.size(), 1u) << r.out;
      EXPECT_EQ(meaningAt.size(), 1u) << r.out;
    }
}

// `--gl 4.1` and `--gl es3.0` draw every step's default picture as GL 4.5 does: within 1/255 on at least 99.9 %
// of the pixels (the one set of shaders, compiled for each tier; llvmpipe runs the same code for all three),
// and the metadata names the tier that drew it (tests/tiers.h: Mesa standing in for each).
//
// And they count what GL 4.5 counts (shaders/common/counters.glsl): 4.5 with atomics over every fragment
// shaded, 4.1 and ES 3.0 per visible pixel. The two differ only where a fragment is hidden behind another
// (a pixel of overdraw), so a count may be lower, by at most 1 % here (measured at 160x120: 4 of 14598
// fragments in 10.4, none elsewhere; 8 of 13308 in 10.1 at 320x240). A largest value is that of a visible
// fragment and a mean one over them: within 2 % (measured: 0.4 %, 10.4's mean mip level, 2.921 from ES 3.0's
// derivatives against 2.909 from textureQueryLod). A counter of another stage (10.5's tessellation runs) is
// not counted per pixel, and the file says null for it. Where the defaults leave a counter at 0, a second
// setting of the step makes it count (10.1's flipped normals at a = 1, 10.2's pole error with the lecture's
// tangents seen from above, 10.4's Toksvig pixels), and the test asserts it did. 10.2's tangent-frame lines,
// instanced where they once needed a geometry shader, are drawn on every tier; their counts are not compared,
// as the lines hide the sphere's fragments from a count per visible pixel (measured: 9584 of 11228).
TEST(Cli, EveryStepDrawsAndCountsOnEachGlTierAsGl45Does) {
  const fs::path dir = testDir();
  struct Case {
    std::string step, sets, counts;  // the step, its --set values, a counter they make count
    bool countsCompared = true;
  };
  const std::vector<Case> cases = {{"10.1", "", ""},
                                   {"10.1", "a=1", "flipped"},
                                   {"10.2", "", ""},
                                   {"10.2", "tangents=lecture cam_pitch=70", "max_cap_error"},
                                   {"10.2", "frames=0.3 prec=16", "", false},
                                   {"10.3", "", ""},
                                   {"10.4", "", ""},
                                   {"10.4", "mip_right=toksvig", "toksvig"},
                                   {"10.5", "", ""},
                                   {"10.6", "", ""}};
  for (const auto& [step, set, counts, countsCompared] : cases) {
    SCOPED_TRACE(step + " " + set);
    std::map<std::string, Image> drawn;
    std::map<std::string, nlohmann::json> counted;
    for (const auto& [tier, env] : test::tierEnvironment()) {
      std::string sets;
      std::istringstream words(set);
      for (std::string w; words >> w;) sets += " --set " + w;
      const std::string out = (dir / (step + "_" + std::to_string(std::hash<std::string>{}(set)) + "_" + tier)).string();
      const Result r = runCglab("--gl " + tier + " render " + step + sets + " --size 160x120 --counters -o " + out, env);
      ASSERT_EQ(r.status, 0) << tier << ": " << r.err;
      const std::string name = tier == "4.5" ? "GL 4.5 core" : tier == "4.1" ? "GL 4.1 core" : "OpenGL ES 3.0";
      EXPECT_EQ(readMetadata(out + ".png").at("cglab.gl"), name);
      drawn[tier] = readImage(out + ".png");
      counted[tier] = nlohmann::json::parse(slurp(out + ".counters.json"));
      EXPECT_EQ(counted[tier]["gl"], name);
      EXPECT_EQ(counted[tier]["counting"], tier == "4.5" ? "atomics" : "per visible pixel");
    }
    const Image& reference = drawn.at("4.5");
    const nlohmann::json& atomics = counted.at("4.5")["counters"];
    ASSERT_FALSE(atomics.empty()) << "every step counts something";
    if (!counts.empty()) {
      EXPECT_GT(atomics.at(counts).at("value").get<double>(), 0) << counts << " must count here";
    }
    for (const char* tier : {"4.1", "es3.0"}) {
      const double within = test::shareWithin(reference, drawn.at(tier), 1.5f / 255);
      const size_t pixels = reference.pixels.size() / size_t(reference.channels);
      size_t lit = 0;
      for (size_t k = 0; k < pixels; ++k) lit += reference.pixels[k * reference.channels] > 0.5f / 255;
      std::printf("%s %s %s: %.4f %% of the pixels within 1/255 of GL 4.5\n", step.c_str(), set.c_str(), tier, 100 * within);
      EXPECT_GT(lit, pixels / 10) << "the step's picture must not be black";
      EXPECT_GE(within, 0.999) << tier;

      if (!countsCompared) continue;
      const nlohmann::json& perPixel = counted.at(tier)["counters"];
      const double fragments = atomics.at("fragments").at("value").get<double>();
      const double visible = perPixel.at("fragments").at("value").get<double>();
      ASSERT_GT(fragments, 0) << "the step's frame must shade fragments";
      for (const auto& [name, counter] : atomics.items()) {
        SCOPED_TRACE(std::string(tier) + " " + name);
        ASSERT_TRUE(perPixel.contains(name));
        const nlohmann::json &value = counter.at("value"), &v = perPixel.at(name).at("value");
        if (name == "tes_runs") {
          EXPECT_TRUE(v.is_null()) << "a tessellation counter is not counted per pixel";
          continue;
        }
        ASSERT_TRUE(value.is_number() && v.is_number()) << value << " " << v;
        const double a = value.get<double>(), b = v.get<double>();
        std::printf("%s %s %s %s: %.6g with atomics, %.6g per pixel\n", step.c_str(), set.c_str(), tier, name.c_str(), a, b);
        if (counter.at("kind") == "events") {
          EXPECT_LE(b, a);
          EXPECT_GE(b, 0.99 * a);
        } else if (counter.at("kind") == "max") {
          EXPECT_NEAR(b, a, 0.02 * std::abs(a) + 1e-6);
        } else {  // a sum: its mean over the fragments counted
          EXPECT_NEAR(b / visible, a / fragments, 0.02 * std::abs(a / fragments) + 1e-6);
        }
      }
    }
  }
}

// Below the tiers, or a tier the machine cannot make: one line naming what it offers, exit 1.
TEST(Cli, ATierTheMachineCannotMakeIsNamed) {
  const Result r = runCglab("--gl 4.5 render 10.1 -o " + (testDir() / "x").string(), "MESA_GL_VERSION_OVERRIDE=3.3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("GL 4.5 core"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("it offers 3.3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CG Lab needs GL 4.5 core, GL 4.1 core or OpenGL ES 3.0"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_FALSE(fs::exists(testDir() / "x.png"));
  const Result bad = runCglab("--gl 3.3 list");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--gl 3.3"), std::string::npos) << bad.err;
}

// What a tier cannot do is said: 10.5's tessellation on OpenGL ES 3.0 exits 2 naming the tier, before any
// file is written.
TEST(Cli, AChoiceTheTierCannotDrawExitsTwoNamingTheTier) {
  const Result r = runCglab("--gl es3.0 render 10.5 --set variant=tessellation -o " + (testDir() / "t").string(),
                            test::tierEnvironment().at("es3.0"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("OpenGL ES 3.0 has no tessellation shaders"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_FALSE(fs::exists(testDir() / "t.png"));
}
