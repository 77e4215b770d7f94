// The deck (slides/chapter10.md, `cglab slides`): what its slides must carry (the lecture's code as the
// lecture has it, its title slide, the TBN equation, speaker notes, colour scales) and must not (grading
// markers), and the build's checks: a slide that runs past its edges fails it, named, and so does Chinese
// drawn as boxes. The checks run Marp and headless Chromium on small decks written here.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "common/commands/figure.h"
#include "common/commands/slides.h"
#include "common/commands/image_files.h"
#include "common/params/params.h"
#include "tests/support.h"

using namespace cglab;
namespace fs = std::filesystem;

namespace {

const std::string kDeck = CGLAB_SOURCE_DIR "/slides/chapter10.md";

std::vector<std::string> figureIds() {
  std::vector<std::string> ids;
  for (const auto& f : readManifest(CGLAB_SOURCE_DIR "/slides/figures.toml")) ids.push_back(f.id);
  return ids;
}

// The deck as `cglab slides` gives it to Marp, code includes resolved (figures not inlined).
std::string resolved() { return resolveDeck(kDeck, "unused", "unused", figureIds(), false); }

// The slides of a resolved deck: the text between the `---` separators after the front matter.
std::vector<std::string> slidesOf(const std::string& deck) {
  std::vector<std::string> slides;
  size_t at = deck.find("\n---\n", deck.find("---\n") + 4) + 5;  // past the front matter
  while (at < deck.size()) {
    const size_t next = deck.find("\n---\n", at);
    slides.push_back(deck.substr(at, next == std::string::npos ? std::string::npos : next - at));
    at = next == std::string::npos ? deck.size() : next + 5;
  }
  return slides;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(Deck, NoSlideShowsAGradingMarker) {
  const std::string deck = resolved();
  ASSERT_NE(deck.find("calcNewNormal"), std::string::npos);  // resolved, with the code in it
  EXPECT_EQ(deck.find("TODO("), std::string::npos);
  // the project's shaders do carry them: the include drops them
  EXPECT_NE(slurp(CGLAB_SOURCE_DIR "/shaders/10_surface_detail/procedural_bump.frag").find("// TODO(bump) begin"),
            std::string::npos);
}

// The lines the lecture's slides show, character for character (the lecture's 10.1 fragment shader, its
// sphere-tangent loop, calcNewNormal(), the moon's blend and the height-mapping vertex shader).
TEST(Deck, QuotesTheLecturesCodeAsTheLectureHasIt) {
  const std::string deck = resolved();
  for (const char* line : {
           "float a = 0.25;        // a controls height of bumps",
           "float b = 100.0;       // b controls width of bumps",
           "float x = originalVertex.x;", "float y = originalVertex.y;", "float z = originalVertex.z;",
           "N.x = varyingNormal.x + a*sin(b*x);    // perturb normal using sine",
           "N.z = varyingNormal.z + a*sin(b*z);", "N = normalize(N);",
           "for (int i=0; i<=prec; i++) {", "float y = (float)cos(toRadians(180-i*180/(prec)));",
           "{ tangent[i*(prec+1)+j] = glm::vec3(0,0,-1);    // if N/S pole, set tangent to -Z axis",
           "{ tangent[i*(prec+1)+j] = glm::cross(glm::vec3(0,1,0), glm::vec3(x,y,z));",
           "vec3 bitangent = cross(tangent, normal);", "mat3 tbn = mat3(tangent, bitangent, normal);    // build TBN matrix",
           "vec4 texel = texture(s1,tc); // standard texture",
           "vec4 p = vec4(vertPos,1.0) + vec4((vertNormal * ((texture(h,texCoord).r)/5.0f)),1.0f);",
           "gl_Position = proj_matrix * mv_matrix * p;"})
    EXPECT_NE(deck.find(line), std::string::npos) << line;
}

TEST(Deck, TitleSlideNamesTheLecturerAndTheTbnMatrixIsShown) {
  const std::vector<std::string> slides = slidesOf(resolved());
  ASSERT_GT(slides.size(), 30u);
  EXPECT_NE(slides[0].find("第十章 增强表面细节"), std::string::npos);
  EXPECT_NE(slides[0].find("陈中贵"), std::string::npos);
  EXPECT_NE(slides[0].find("厦门大学信息学院"), std::string::npos);
  int tbn = 0;
  for (const auto& s : slides)
    tbn += s.find("TBN = \\begin{bmatrix} T_x & B_x & N_x \\\\ T_y & B_y & N_y \\\\ T_z & B_z & N_z \\end{bmatrix}") !=
           std::string::npos;
  EXPECT_EQ(tbn, 1);
}

// Every slide has a speaker note: an HTML comment that is not a Marp directive (`<!-- _class: x -->`).
TEST(Deck, EverySlideHasSpeakerNotes) {
  static const std::regex note(R"(<!--\s*(?![_a-z]+:)[\s\S]*?-->)");
  const std::vector<std::string> slides = slidesOf(resolved());
  ASSERT_GT(slides.size(), 30u);
  for (size_t i = 0; i < slides.size(); ++i) EXPECT_TRUE(std::regex_search(slides[i], note)) << "slide " << i + 1;
}

// A figure in false colour (an error, a mip level, a length) is shown with its scale: a slide that shows
// one also shows a colour scale drawn by slides/plots.py or says in words what the colours mean.
TEST(Deck, EveryFalseColourFigureHasItsScale) {
  std::vector<std::string> falseColour;
  for (const auto& f : readManifest(CGLAB_SOURCE_DIR "/slides/figures.toml"))
    for (const auto& s : f.sets)
      for (const char* view : {"view=tangent_error", "view=lod", "view=mip_level", "view=normal_length", "view=height_error"})
        if (s == view) falseColour.push_back(f.id);
  ASSERT_GE(falseColour.size(), 5u);
  const std::vector<std::string> slides = slidesOf(resolved());
  for (const auto& id : falseColour) {
    int shown = 0;
    for (const auto& s : slides) {
      if (s.find("/" + id + ".png)") == std::string::npos) continue;
      ++shown;
      EXPECT_TRUE(s.find("_scale_") != std::string::npos || s.find("颜色：") != std::string::npos) << id;
    }
    EXPECT_GT(shown, 0) << id << " is on no slide";
  }
}

// The shimmer sequence becomes an animated GIF: every frame a subimage, at the sequence's rate.
TEST(Deck, ASequenceBecomesAnAnimatedGif) {
  const fs::path dir = test::scratchDir("deck");
  std::vector<Image> frames(3);
  for (int k = 0; k < 3; ++k) {
    frames[k].width = 8, frames[k].height = 4, frames[k].channels = 3;
    frames[k].pixels.assign(8 * 4 * 3, k / 2.0f);
  }
  const std::string gif = (dir / "seq.gif").string();
  writeAnimatedGif(gif, frames, 6);
  auto in = OIIO::ImageInput::open(gif);
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_NEAR(in->spec().get_float_attribute("FramesPerSecond"), 6.0, 0.3);  // GIF's delays are in 1/100 s
  int n = 0;
  std::vector<float> px(8 * 4 * 3);
  while (in->seek_subimage(n, 0)) {
    ASSERT_TRUE(in->read_image(n, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
    EXPECT_NEAR(px[0], n / 2.0f, 1.0 / 255) << "frame " << n;  // GIF stores 8 bits
    ++n;
  }
  EXPECT_EQ(n, 3);
  frames[1].width = 4;
  EXPECT_THROW(writeAnimatedGif(gif, frames, 6), InputError);
}

// A slide whose list runs off its bottom, and one with a box wider than the slide, fail the build, each
// named by number and heading; nothing is written. The fitting deck is built, HTML and PDF.
TEST(Deck, ASlideThatRunsPastItsEdgeFailsTheBuildNamingIt) {
  const fs::path dir = test::scratchDir("deck");
  const std::string head = "---\nmarp: true\nlang: zh-CN\n---\n\n# 第一页\n\n短短的一行。\n\n<!-- 备注 -->\n";
  std::string tall = "\n---\n\n## 太长的列表\n\n";
  for (int i = 1; i <= 20; ++i) tall += "- 第 " + std::to_string(i) + " 行\n";
  const std::string wide = "\n---\n\n## 太宽的表格\n\n<div style=\"width: 1500px\">宽</div>\n";
  std::ofstream(dir / "bad.md") << head << tall << wide;
  std::ofstream(dir / "good.md") << head;
  const std::string html = (dir / "deck.html").string(), pdf = (dir / "deck.pdf").string();
  fs::remove(html), fs::remove(pdf);
  try {
    buildDeck((dir / "bad.md").string(), html, pdf);
    ADD_FAILURE() << "an overflowing deck was built";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2 slides run past the slide"), std::string::npos) << what;
    EXPECT_NE(what.find("slide 2 (太长的列表) by "), std::string::npos) << what;
    EXPECT_NE(what.find("slide 3 (太宽的表格) by "), std::string::npos) << what;
    EXPECT_EQ(what.find("slide 1 "), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(html));
  EXPECT_FALSE(fs::exists(pdf));

  buildDeck((dir / "good.md").string(), html, pdf);
  EXPECT_NE(slurp(html).find("第一页"), std::string::npos);
  ASSERT_TRUE(fs::exists(pdf));
  EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-");
}

// With no font that has Chinese glyphs (fontconfig shown only DejaVu), `slides` refuses to start, and a deck
// built anyway fails: Chromium would draw its Chinese as boxes.
TEST(Deck, ChineseWithoutACjkFontFailsTheBuild) {
  const fs::path dir = test::scratchDir("deck");
  ASSERT_TRUE(fs::is_directory("/usr/share/fonts/truetype/dejavu")) << "needs Debian's fonts-dejavu-core";
  std::ofstream(dir / "fonts.conf") << "<?xml version=\"1.0\"?>\n<fontconfig><dir>/usr/share/fonts/truetype/dejavu</dir>"
                                       "<cachedir>" << (dir / "fc-cache").string() << "</cachedir></fontconfig>\n";
  std::ofstream(dir / "zh.md") << "---\nmarp: true\nlang: zh-CN\n---\n\n# 中文\n\n<!-- 备注 -->\n";
  EXPECT_NO_THROW(requireDeckTools());  // this machine has one
  setenv("FONTCONFIG_FILE", (dir / "fonts.conf").c_str(), 1);
  std::string tools, build;
  try {
    requireDeckTools();
  } catch (const InputError& e) {
    tools = e.what();
  }
  try {
    buildDeck((dir / "zh.md").string(), (dir / "zh.html").string(), (dir / "zh.pdf").string());
  } catch (const InputError& e) {
    build = e.what();
  }
  unsetenv("FONTCONFIG_FILE");
  EXPECT_NE(tools.find("no font with Chinese glyphs is installed"), std::string::npos) << tools;
  EXPECT_NE(build.find("Chromium draws its Chinese as boxes"), std::string::npos) << build;
  EXPECT_FALSE(fs::exists(dir / "zh.pdf"));
}

// Every measured number in the prose is a placeholder the build fills from what the benches recorded, and its
// slide's notes name the bench (`cglab bench 10.4` for a 10.4_ key), which `cglab slides` therefore runs.
TEST(Deck, EveryMeasuredNumberNamesItsBench) {
  static const std::regex number(R"(\{\{(([0-9]+\.[0-9]+)_[A-Za-z0-9_.]*?)[\[.])");
  int numbers = 0;
  for (const auto& s : slidesOf(resolved()))
    for (std::sregex_iterator it(s.begin(), s.end(), number), end; it != end; ++it, ++numbers)
      EXPECT_NE(s.find("cglab bench " + (*it)[2].str()), std::string::npos) << (*it)[1] << " in\n" << s;
  EXPECT_GE(numbers, 10);
}

TEST(Deck, MeasuredNumbersArePrintedFromTheBenchesRecords) {
  const fs::path dir = test::scratchDir("deck");
  using J = nlohmann::json;
  const J measured = {
      {"10.4_mip_bias", J::array({{{"mip", "none"}, {"bias_percent", 0.5}}, {{"mip", "toksvig"}, {"bias_percent", 1.25}}})},
      {"10.3_normal_maps", {{"slope_ratio", 1.94}}},
      {"10.1_flip_share_vs_a", J::array({{{"a", 0.9}, {"x", 0.5}}, {{"a", 1.0}, {"x", 0.0761}}})}};
  auto resolve = [&](const std::string& text) {
    std::ofstream(dir / "d.md") << text;
    return resolveDeck((dir / "d.md").string(), dir.string(), dir.string(), {}, false, &measured);
  };
  EXPECT_EQ(resolve("a {{10.4_mip_bias[mip=toksvig].bias_percent:%.1f}} % b {{10.3_normal_maps.slope_ratio:%.1f}}x\n"),
            "a 1.2 % b 1.9x\n");  // printf rounds the tie 1.25 to even
  EXPECT_EQ(resolve("{{10.1_flip_share_vs_a[a=1].x*100:%.1f}} %\n"), "7.6 %\n");
  auto errorFor = [&](const std::string& text) {
    try {
      resolve(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorFor("x\n{{10.5_terrain.rms:%.1f}}\n").find("d.md:2: {{10.5_terrain.rms:%.1f}} is not in what the benches recorded"),
            std::string::npos);
  EXPECT_NE(errorFor("{{10.4_mip_bias[mip=aniso].bias_percent:%.1f}}\n").find("is not in what the benches recorded"),
            std::string::npos);
  EXPECT_NE(errorFor("{{10.4_mip_bias}}\n").find("d.md:1: a {{...}} that is not a measured number"), std::string::npos);
}

namespace cglab {
namespace {

// Each figure of the HTML deck opens its step live in the browser's site at the figure's values; plots do not
TEST(Deck, EveryFigureLinksToItsStepLive) {
  std::map<std::string, std::string> live;
  for (const auto& f : readManifest(CGLAB_SOURCE_DIR "/slides/figures.toml")) live[f.id] = "web/index.html" + figureAddress(f);
  const std::string deck = resolveDeck(kDeck, "figs", "plots", figureIds(), false, nullptr, live);
  size_t linked = 0;
  for (const auto& [id, url] : live)
    if (deck.find("(figs/" + id + ".png)](" + url + ")") != std::string::npos) ++linked;
  EXPECT_GT(linked, 10u) << "figures shown with a live link";
  EXPECT_FALSE(std::regex_search(deck, std::regex(R"(\(plots/[^)]*\)\]\()"))) << "a plot is not a step's picture";
  const std::string bump = live.at(readManifest(CGLAB_SOURCE_DIR "/slides/figures.toml").front().id);
  EXPECT_EQ(bump.rfind("web/index.html#10.", 0), 0u) << bump;
}

}  // namespace
}  // namespace cglab
