// A bad value never costs the picture (common/lesson/last_good.h), and legal inputs that are likely wrong are
// named with their number (Resources::inputNotes).
#include <gtest/gtest.h>

#include "common/lesson/last_good.h"
#include "common/i18n/text.h"
#include "common/image/image_io.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;

namespace {

// The frame LastGood draws of `p`, read back.
std::vector<unsigned char> drawn(LastGood& lastGood, PreparedStep& s, const ParamSet& p, gl::Framebuffer& fb) {
  lastGood.draw(Headless::get().renderer(), *s.step, p, fb, Measure::None);
  return fb.readColor();
}

// `param` set to each file that cannot be read: the frame equals the one before, pixel for pixel; the refusal
// names the file, the reason and the value drawn instead; the camera still turns; the good value again ends it.
void expectLastGoodKept(const std::string& step, const std::string& param, const std::vector<std::string>& bad) {
  PreparedStep s = prepare(step, {});
  Headless::get();  // the GL context, before any framebuffer
  gl::Framebuffer fb(160, 120);
  LastGood lastGood;
  ParamSet p = s.params;
  const auto good = drawn(lastGood, s, p, fb);
  const std::string goodValue = p.str(param);
  for (const std::string& file : bad) {
    SCOPED_TRACE(file);
    p.set(param, file);
    EXPECT_EQ(drawn(lastGood, s, p, fb), good) << "the frame changed with a value that cannot be read";
    ASSERT_EQ(lastGood.refused().count(param), 1u);
    const LastGood::Refusal& r = lastGood.refused().at(param);
    EXPECT_EQ(r.value, file);
    EXPECT_EQ(r.drawn, goodValue);
    EXPECT_NE(r.why.find(file), std::string::npos) << r.why;
    p.set("cam_yaw", "40");  // the other parameters are drawn as set
    EXPECT_NE(drawn(lastGood, s, p, fb), good) << "the camera did not turn while a value was refused";
    EXPECT_EQ(lastGood.refused().count(param), 1u) << "the refusal ended while the value stayed";
    p.set("cam_yaw", s.params.text("cam_yaw"));
    p.set(param, goodValue);
    EXPECT_EQ(drawn(lastGood, s, p, fb), good);
    EXPECT_TRUE(lastGood.refused().empty()) << "the refusal stayed after the good value came back";
  }
}

}  // namespace

TEST(LastGood, AnImageThatCannotBeReadKeepsTheLastGoodPicture) {
  const std::string text = writeScratchFile("last_good", "fake.png", "not an image\n");
  const std::string empty = writeScratchFile("last_good", "empty.png", "");
  const std::string truncated = writeScratchFile("last_good", "cut.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  expectLastGoodKept("10.2", "normal_map", {text, empty, truncated});
  expectLastGoodKept("10.3", "texture", {text});
}

TEST(LastGood, ABrokenMeshKeepsTheLastGoodPicture) {
  const std::string broken = writeScratchFile("last_good", "broken.obj", "v 0 0 0\nv 1 0\nf 1 2 3\n");
  const std::string faceless = writeScratchFile("last_good", "faceless.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  const std::string unknown = writeScratchFile("last_good", "mesh.stl", "solid x\n");
  expectLastGoodKept("10.2", "mesh", {broken, faceless, unknown});
}

// The refusal is in the panel's language: under zh the reader's message is the catalogue's Chinese.
TEST(LastGood, TheReasonIsInThePanelsLanguage) {
  const std::string text = writeScratchFile("last_good", "fake.png", "not an image\n");
  PreparedStep s = prepare("10.2", {});
  Headless::get();
  gl::Framebuffer fb(64, 48);
  LastGood lastGood;
  ParamSet p = s.params;
  drawn(lastGood, s, p, fb);
  setLanguage(Lang::Zh);
  p.set("normal_map", text);
  drawn(lastGood, s, p, fb);
  setLanguage(Lang::En);
  ASSERT_EQ(lastGood.refused().count("normal_map"), 1u);
  EXPECT_NE(lastGood.refused().at("normal_map").why.find("无法读取"), std::string::npos) << lastGood.refused().at("normal_map").why;
}

// A colour image taken for a normal map, and a mesh whose uvs span no area, are named with their number; the
// chapter's own inputs, at every step's defaults, are not.
TEST(InputNotes, NameAColourImageTakenForANormalMapAndUvsThatSpanNoArea) {
  for (const auto& factory : steps()) {
    const std::string id = factory()->info().id;
    const Render r = renderStep(id, {}, 64, 48);
    for (const auto& n : r.stats.inputNotes) ADD_FAILURE() << id << " at its defaults: " << n.label << ": " << n.text;
  }
  // a light grey picture, c = 230/255 in every channel: each texel decodes to 2c − 1 = 0.804 a channel, of
  // length √3 · 0.804 = 1.393, where a normal map's is 1
  const std::string grey = (scratchDir("input_notes") / "grey.png").string();
  writePng(grey, 8, 8, 3, std::vector<unsigned char>(8 * 8 * 3, 230), {});
  const Render colour = renderStep("10.2", {"normal_map=" + grey}, 64, 48);
  ASSERT_EQ(colour.stats.inputNotes.size(), 1u);
  EXPECT_EQ(colour.stats.inputNotes[0].label, "normal_map");
  const double expected = std::sqrt(3.0) * (2 * 230 / 255.0 - 1);
  EXPECT_NE(colour.stats.inputNotes[0].text.find(trf("%.3f", expected)), std::string::npos) << colour.stats.inputNotes[0].text;
  EXPECT_TRUE(colour.stats.inputNotes[0].warning);

  // a quad whose four corners share one uv: both its triangles span no uv area
  const std::string flat = writeScratchFile("input_notes", "flat_uv.obj",
                                            "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0.5 0.5\nvn 0 0 1\n"
                                            "f 1/1/1 2/1/1 3/1/1 4/1/1\n");
  const Render quad = renderStep("10.2", {"mesh=" + flat}, 64, 48);
  ASSERT_EQ(quad.stats.inputNotes.size(), 1u);
  EXPECT_EQ(quad.stats.inputNotes[0].label, "mesh");
  EXPECT_EQ(quad.stats.inputNotes[0].text.rfind("2 of 2 triangles", 0), 0u) << quad.stats.inputNotes[0].text;
}
