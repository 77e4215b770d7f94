// The measured notes: in the student's language, every note every step writes exists in Chinese; and they describe the
// frame their counters came from.
#include <gtest/gtest.h>

#include <regex>

#include "common/i18n/text.h"
#include "tests/support.h"

using namespace cglab;

// Every step, at its defaults and at each choice of each of its choice parameters that this GL tier draws (ES
// 3.0 has no tessellation), drawn measured (the notes of a measurement), as drawn without measuring, and
// before any frame: under zh, no text the notes ask for is missing from the catalogues, and no note shows a
// printf specifier.
TEST(Notes, EveryNoteOfEveryStepIsInChinese) {
  Headless& headless = Headless::get();  // the GL context, before any framebuffer
  struct English {  // back to English however the test ends, for the tests after it in this process
    ~English() { setLanguage(Lang::En); }
  } english;
  setLanguage(Lang::Zh);
  const std::regex unformatted("%[-+#0]*[0-9]*(\\.[0-9]+)?[a-zA-Z]");
  size_t notes = 0;
  for (const auto& make : steps()) {
    const std::string id = make()->info().id;
    std::vector<std::vector<std::string>> variants = {{}};
    const PreparedStep defaults = prepare(id, {});
    for (const auto& d : defaults.params.decls())
      if (d.type == ParamType::Enum)
        for (size_t k = 0; k < d.choices.size(); ++k)
          if (unavailableChoice(d, k).empty()) variants.push_back({d.name + "=" + d.choices[k]});
    for (const auto& sets : variants) {
      PreparedStep s = prepare(id, sets);
      gl::Framebuffer fb(64, 48);
      const FrameStats stats = headless.draw(*s.step, s.params, fb, Measure::Now);
      ASSERT_TRUE(stats.measured) << id;
      for (const Measured& m : {stats.measured->counters, stats.unmeasured, Measured()})
        for (const Note& n : s.step->notes(s.params, m)) {
          ++notes;
          EXPECT_TRUE(chinese(n.label)) << id << ": note label \"" << n.label << "\"";
          EXPECT_FALSE(std::regex_search(n.text, unformatted)) << id << " " << n.label << ": " << n.text;
        }
    }
  }
  setLanguage(Lang::En);
  std::string missing;
  for (const auto& t : untranslated()) missing += "  \"" + t + "\"\n";
  EXPECT_TRUE(missing.empty()) << "asked for in Chinese, in no catalogue:\n" << missing;
  EXPECT_GT(notes, 100u);
}

// The notes describe the frame their counters came from, not the step's latest frame: the window samples its
// measurement, so the frame on the screen may be newer than the measured one (a terrain of 16 vertices a side
// measured, then one of 64 drawn by the same step).
TEST(Notes, DescribeTheFrameTheirCountersCameFrom) {
  Headless& headless = Headless::get();
  PreparedStep coarse = prepare("10.5", {"grid=16"});
  const PreparedStep fine = prepare("10.5", {"grid=64"});
  gl::Framebuffer fb(64, 48);
  const FrameStats measured = headless.draw(*coarse.step, coarse.params, fb, Measure::Now);
  const FrameStats later = headless.draw(*coarse.step, fine.params, fb);
  ASSERT_TRUE(measured.measured);
  auto mesh = [&](const ParamSet& p, const Measured& m) {
    for (const Note& n : coarse.step->notes(p, m))
      if (n.label == "mesh") return n.text;
    return std::string("(no mesh line)");
  };
  EXPECT_EQ(mesh(coarse.params, measured.measured->counters).rfind("16 × ", 0), 0u) << mesh(coarse.params, measured.measured->counters);
  EXPECT_EQ(mesh(fine.params, later.unmeasured).rfind("64 × ", 0), 0u) << mesh(fine.params, later.unmeasured);
}
