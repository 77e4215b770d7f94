// The figure manifest and the deck: every entry exports, re-renders bit for bit from its own metadata,
// bad entries name their line, and the deck finds every figure and shader file it references.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/commands/figure.h"
#include "common/commands/slides.h"
#include "common/image/image_io.h"
#include "common/params/params.h"
#include "tests/tiers.h"

using namespace cglab;
namespace fs = std::filesystem;

namespace {

fs::path testDir() {
  const fs::path d = fs::path(CGLAB_TEST_TMP) / "figures" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

int run(const std::string& args, const fs::path& log) {
  const int rc = std::system((CGLAB_BINARY " " + args + " > " + log.string() + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string errorOf(const std::string& manifestText, const fs::path& dir) {
  std::ofstream(dir / "m.toml") << manifestText;
  try {
    readManifest((dir / "m.toml").string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kManifest = CGLAB_SOURCE_DIR "/slides/figures.toml";

}  // namespace

TEST(Figures, EveryEntryOfTheManifestIsExported) {
  const fs::path dir = testDir();
  ASSERT_EQ(run("export " + kManifest + " -o " + dir.string(), dir / "log"), 0) << slurp(dir / "log");
  for (const auto& f : readManifest(kManifest)) {
    const std::string png = (dir / f.id).string() + (f.frames > 0 ? ".0000.png" : ".png");
    EXPECT_TRUE(fs::exists(png)) << png;
    for (const auto& aov : f.aovs) EXPECT_TRUE(fs::exists((dir / f.id).string() + "." + aov + ".exr"));
  }
  EXPECT_NE(slurp(dir / "log").find("figures written to"), std::string::npos);
}

// Every figure of the manifest exported on GL 4.1 core and on OpenGL ES 3.0 (tests/tiers.h) is the GL 4.5
// one: within 1/255 on at least 99.9 % of its pixels (every frame of a sequence). A figure a tier cannot draw
// is named with the reason and not written: on ES 3.0 exactly those whose settings ask for 10.5's
// tessellation, and the export exits 2 for them. One kind is not the same on ES 3.0: a view of the mip level
// (10.3's `lod`, 10.4's `mip_level`), which ES cannot ask the sampler for. There shaders/common/lod.glsl
// computes the spec's level from the footprint's length, where llvmpipe (whose level textureQueryLod gives
// on 4.5) takes the footprint's largest component, as the spec allows: the two differ by up to log2 √2 =
// 0.5 level, and a level's colour moves a channel by 1 per level, so those figures are held within half a
// level, 128/255 (measured on ES: 10.4_mip_level 35.8 % of its pixels within 1/255, at most 110/255 apart;
// 10.3_seam_mip_level 99.39 %, at most 12/255).
TEST(Figures, EveryFigureOnEachGlTierIsTheGl45One) {
  const fs::path dir = testDir();
  const std::vector<FigureSpec> figures = readManifest(kManifest);
  auto has = [](const FigureSpec& f, const std::string& set) {  // in the figure's settings or a panel's
    std::vector<std::string> sets = f.sets;
    for (const auto& p : f.panels) sets.insert(sets.end(), p.sets.begin(), p.sets.end());
    return std::find(sets.begin(), sets.end(), set) != sets.end();
  };
  auto tessellated = [&](const FigureSpec& f) { return has(f, "variant=tessellation"); };
  for (const std::string tier : {"4.5", "4.1", "es3.0"}) {  // GL 4.5's first: the reference
    SCOPED_TRACE(tier);
    const std::string& env = test::tierEnvironment().at(tier);
    const fs::path out = dir / tier;
    const int rc = std::system((env + " " CGLAB_BINARY " --gl " + tier + " export " + kManifest + " -o " + out.string() +
                                " > " + (dir / "log").string() + " 2>&1").c_str());
    const std::string log = slurp(dir / "log");
    size_t refused = 0;
    for (size_t at = log.find("has no tessellation shaders"); at != std::string::npos;
         at = log.find("has no tessellation shaders", at + 1))
      ++refused;
    size_t cannot = 0;
    for (const auto& f : figures) cannot += tier == "es3.0" && tessellated(f);
    EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, cannot ? 2 : 0) << log;
    EXPECT_EQ(refused, cannot) << log;
    if (tier == "es3.0") {
      EXPECT_GT(cannot, 0u) << "the manifest has no tessellated figure: the refusal is not tested";
    }
    if (tier == "4.5") continue;
    for (const auto& f : figures) {
      SCOPED_TRACE(f.id);
      const std::string png = f.id + (f.frames > 0 ? ".0000.png" : ".png");
      if (tier == "es3.0" && tessellated(f)) {
        EXPECT_FALSE(fs::exists(out / png)) << "a figure the tier cannot draw was written";
        continue;
      }
      const bool levelView = tier == "es3.0" && (has(f, "view=lod") || has(f, "view=mip_level"));
      const float bound = levelView ? 128.5f / 255 : 1.5f / 255;
      for (int frame = 0; frame < std::max(f.frames, 1); ++frame) {
        char name[32] = "";
        if (f.frames > 0) std::snprintf(name, sizeof name, ".%04d", frame);
        const Image a = readImage((dir / "4.5" / (f.id + name + ".png")).string());
        const Image b = readImage((out / (f.id + name + ".png")).string());
        const double within = test::shareWithin(a, b, bound);
        if (frame == 0)
          std::printf("%s %s: %.4f %% within %s of GL 4.5\n", tier.c_str(), f.id.c_str(), 100 * within,
                      levelView ? "half a level (128/255)" : "1/255");
        EXPECT_GE(within, 0.999) << "frame " << frame;
      }
    }
  }
}

// A single supersampled render and a composite with captions, each re-rendered from its own PNG. The reference
// is the export itself: the property is reproduction from the metadata, for which no independent image exists.
TEST(Figures, ReRenderingFromMetadataIsBitExact) {
  const fs::path dir = testDir();
  std::ofstream(dir / "m.toml") << R"(
[[figure]]
id = "single"
step = "10.1"
size = "96x72"
supersample = 2
set = { a = 0.4, object = "sphere" }

[[figure]]
id = "panels"
step = "10.2"
size = "64x64"
[[figure.panel]]
caption = "T"
set = { view = "tangent" }
[[figure.panel]]
caption = "N"
set = { view = "normal" }

[[figure]]
id = "split"
step = "10.1"
size = "80x60"
layout = "split"
[[figure.panel]]
set = { variant = "lecture", a = 1.0 }
[[figure.panel]]
set = { variant = "surface_gradient", a = 1.0 }
)";
  ASSERT_EQ(run("export " + (dir / "m.toml").string() + " -o " + dir.string(), dir / "log"), 0) << slurp(dir / "log");
  for (const char* id : {"single", "panels", "split"}) {
    const std::string first = (dir / id).string() + ".png", again = (dir / id).string() + ".again";
    ASSERT_EQ(run("render --from " + first + " -o " + again, dir / "log2"), 0) << slurp(dir / "log2");
    const Image a = readImage(first), b = readImage(again + ".png");
    EXPECT_EQ(a.width, b.width) << id;
    EXPECT_EQ(a.pixels, b.pixels) << id;
  }
  EXPECT_EQ(readImage((dir / "panels.png").string()).width, 128);
}

TEST(Figures, ManifestErrorsNameTheLine) {
  const fs::path dir = testDir();
  const std::string m = (dir / "m.toml").string();
  EXPECT_NE(errorOf("[[figure]]\nid = \"x\"\nstep = \"10.9\"\n", dir).find(m + ":3: unknown step '10.9'"), std::string::npos);
  EXPECT_NE(errorOf("[[figure]]\nid = \"x\"\nstep = \"10.1\"\n[figure.set]\na = 0.1\nheight = 2\n", dir)
                .find(m + ":6: unknown parameter 'height'"), std::string::npos);
  EXPECT_NE(errorOf("[[figure]]\nid = \"x\"\nstep = \"10.1\"\nset = { a = 7 }\n", dir).find(m + ":4: parameter 'a': out of range"),
            std::string::npos);
  EXPECT_NE(errorOf("[[figure]]\nid = \"x\"\nstep = \"10.1\"\nsize = \"0x5\"\n", dir).find(m + ":4: --size '0x5'"),
            std::string::npos);
  EXPECT_NE(errorOf("[[figure]]\nstep = \"10.1\"\n", dir).find(m + ":1: figure has no id"), std::string::npos);
  EXPECT_NE(errorOf("[[figure]\n", dir).find(m + ":1:"), std::string::npos);
  EXPECT_NE(errorOf("[[figure]]\nid = \"x\"\nstep = \"10.1\"\n[[figure.panel]]\ncaption = \"法线\"\n", dir).find("non-ASCII"),
            std::string::npos);
}

TEST(Figures, AFailingFigureDoesNotStopTheOthers) {
  const fs::path dir = testDir();
  std::ofstream(dir / "m.toml") << "[[figure]]\nid = \"bad\"\nstep = \"10.1\"\nset = { a = 9 }\n"
                                   "[[figure]]\nid = \"good\"\nstep = \"10.1\"\nsize = \"32x24\"\n";
  EXPECT_EQ(run("export " + (dir / "m.toml").string() + " -o " + dir.string(), dir / "log"), 2);
  EXPECT_TRUE(fs::exists(dir / "good.png"));
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  EXPECT_NE(slurp(dir / "log").find("1 of 2 figures written"), std::string::npos) << slurp(dir / "log");
}

// The real deck: every `figure:` id is in the manifest, every code include names an existing file whose
// anchors are found. And a broken reference names the deck's line.
TEST(Deck, FindsEveryFigureAndShaderItReferences) {
  std::vector<std::string> ids;
  for (const auto& f : readManifest(kManifest)) ids.push_back(f.id);
  const std::string deck = resolveDeck(CGLAB_SOURCE_DIR "/slides/chapter10.md", "unused", "unused", ids, false);
  EXPECT_EQ(deck.find("figure:"), std::string::npos);
  EXPECT_EQ(deck.find("<!-- code:"), std::string::npos);
  EXPECT_NE(deck.find("N.x = varyingNormal.x + a*sin(b*x);"), std::string::npos);  // the lecture's line, included

  const fs::path dir = testDir();
  auto errorFor = [&](const std::string& text) {
    std::ofstream(dir / "d.md") << text;
    try {
      resolveDeck((dir / "d.md").string(), dir.string(), dir.string(), ids, false);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorFor("x\n![a](figure:nope)\n").find("d.md:2: figure 'nope' is not in slides/figures.toml"), std::string::npos);
  EXPECT_NE(errorFor("![p](plot:no_such_series)\n").find("d.md:1: plot 'no_such_series' is not one slides/plots.py draws"),
            std::string::npos);
  EXPECT_NE(errorFor("<!-- code: shaders/none.frag -->\n").find("d.md:1: code file shaders/none.frag does not exist"),
            std::string::npos);
  EXPECT_NE(errorFor("<!-- code: shaders/common/ads.glsl \"no such\" \"line\" -->\n").find("fix the anchors"), std::string::npos);
}

// A wrong type, an unknown key, an unbounded sequence, an id that leaves DIR or repeats: each an error naming
// its line (never a silent default), and `export` writes nothing outside DIR and exits 2.
TEST(Figures, EveryDoubtfulLineIsAnError) {
  const fs::path dir = testDir();
  const std::string m = (dir / "m.toml").string(), head = "[[figure]]\nid = \"x\"\nstep = \"10.1\"\n";
  const std::pair<std::string, std::string> cases[] = {
      {head + "size = 640\n", m + ":4: size must be a string WIDTHxHEIGHT"},
      {head + "supersample = \"2\"\n", m + ":4: supersample must be an integer"},
      {head + "supersample = 2.5\n", m + ":4: supersample must be an integer"},
      {head + "frames = \"3\"\n", m + ":4: frames must be an integer"},
      {head + "dt = \"fast\"\n", m + ":4: dt must be a number"},
      {head + "layout = 1\n", m + ":4: layout must be a string"},
      {head + "set = 3\n", m + ":4: set must be a table"},
      {head + "aov = \"normal\"\n", m + ":4: aov must be an array"},
      {head + "aov = [1]\n", m + ":4: an aov is a name in quotes"},
      {head + "sise = \"64x48\"\n", m + ":4: unknown key 'sise' in [[figure]]"},
      {head + "[[figure.panel]]\ncaptoin = \"a\"\n", m + ":5: unknown key 'captoin' in [[figure.panel]]"},
      {head + "[[figure.panel]]\ncaption = 7\n", m + ":5: caption must be a string"},
      {"[[figure]]\nid = 5\nstep = \"10.1\"\n", m + ":2: id must be a string"},
      {"[[figure]]\nid = \"x\"\nstep = 10.1\n", m + ":3: step must be a string"},
      {"[[figure]]\nid = \"s\"\nstep = \"10.4\"\nframes = 100000000\n", m + ":1: figure 's': frames must be 0..600"},
      {"[[figure]]\nid = \"s\"\nstep = \"10.4\"\nframes = -3\n", m + ":1: figure 's': frames must be 0..600"},
      {"[[figure]]\nid = \"s\"\nstep = \"10.4\"\nframes = 2\ndt = 0\n", m + ":1: figure 's': dt must be"},
      {"[[figure]]\nid = \"../x\"\nstep = \"10.1\"\n", m + ":1: figure '../x': id must be a plain file name"},
      {"[[figure]]\nid = \"/tmp/x\"\nstep = \"10.1\"\n", m + ":1: figure '/tmp/x': id must be a plain file name"},
      {"[[figure]]\nid = \".hidden\"\nstep = \"10.1\"\n", "id must be a plain file name"},
      {head + head, m + ":4: duplicate id 'x' (first at " + m + ":1)"},
  };
  for (const auto& [text, mustContain] : cases) {
    SCOPED_TRACE(text);
    EXPECT_NE(errorOf(text, dir).find(mustContain), std::string::npos) << errorOf(text, dir);
  }
  // through the command: exit 2, the line on stderr, nothing written above DIR
  const fs::path out = dir / "out";
  fs::remove_all(out);
  fs::remove(dir / "escaped.png");
  std::ofstream(dir / "m.toml") << "[[figure]]\nid = \"../escaped\"\nstep = \"10.1\"\nsize = \"16x12\"\n";
  EXPECT_EQ(run("export " + m + " -o " + out.string(), dir / "log"), 2);
  EXPECT_NE(slurp(dir / "log").find(m + ":1:"), std::string::npos) << slurp(dir / "log");
  EXPECT_FALSE(fs::exists(dir / "escaped.png"));
}

// A PNG whose cglab.figure metadata is not a figure: bad input (exit 2, one line), not an internal error.
TEST(Figures, CorruptFigureMetadataIsABadInput) {
  const fs::path dir = testDir();
  for (const char* meta : {"{not json", "[1, 2]", "{\"id\": \"x\"}",
                                 R"({"id":"x","step":"10.1","width":1e300,"height":4,"supersample":1,"set":[],"aov":[],"panels":[],"layout":"side_by_side","frames":0,"dt":0.1})",
                                 R"({"id":"../x","step":"10.1","width":8,"height":4,"supersample":1,"set":[],"aov":[],"panels":[],"layout":"side_by_side","frames":0,"dt":0.1})"}) {
    SCOPED_TRACE(meta);
    writePng((dir / "f.png").string(), 1, 1, 3, {0, 0, 0}, {{"cglab.figure", meta}});
    EXPECT_EQ(run("render --from " + (dir / "f.png").string() + " -o " + (dir / "again").string(), dir / "log"), 2)
        << slurp(dir / "log");
    const std::string log = slurp(dir / "log");
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    EXPECT_FALSE(fs::exists(dir / "again.png"));
  }
}
