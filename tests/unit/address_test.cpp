// The browser page's address of a step and its values (common/lesson/address.h).
#include <gtest/gtest.h>

#include "common/lesson/address.h"
#include "common/lesson/step.h"
#include "common/params/params.h"

namespace cglab {
namespace {

TEST(Address, ParsesStepValuesAndLanguage) {
  const Address a = parseAddress("#10.1?a=0.5&b=300&lang=zh");
  EXPECT_EQ(a.step, "10.1");
  ASSERT_EQ(a.values.size(), 2u);
  EXPECT_EQ(a.values[0], (std::pair<std::string, std::string>{"a", "0.5"}));
  EXPECT_EQ(a.values[1], (std::pair<std::string, std::string>{"b", "300"}));
  EXPECT_EQ(a.lang, "zh");
}

TEST(Address, DecodesPercentAndPlusAndKeepsAStrayPercent) {
  const Address a = parseAddress("10.2?normal_map=%2Fpicked%2Fmy+map.png&x=100%&&");
  EXPECT_EQ(a.step, "10.2");
  ASSERT_EQ(a.values.size(), 2u);  // the empty items are skipped
  EXPECT_EQ(a.values[0].second, "/picked/my map.png");
  EXPECT_EQ(a.values[1].second, "100%");
  EXPECT_TRUE(parseAddress("").step.empty());
  EXPECT_TRUE(parseAddress("#").values.empty());
}

TEST(Address, WritesOnlyTheValuesThatDifferFromTheDefaultsAndReadsThemBack) {
  ParamSet p(makeStep("10.1")->params());
  EXPECT_EQ(formatAddress("10.1", p), "#10.1");
  EXPECT_EQ(formatAddress("10.1", p, "en"), "#10.1?lang=en");
  p.set("b=300");
  p.set("a=0.5");
  p.set("light_pos=1,2,3");
  const std::string text = formatAddress("10.1", p, "zh");
  EXPECT_EQ(text, "#10.1?a=0.5&b=300&light_pos=1,2,3&lang=zh");  // declaration order, lang last
  ParamSet back(makeStep("10.1")->params());
  for (const auto& [name, value] : parseAddress(text).values) back.set(name + "=" + value);
  EXPECT_EQ(back.texts(), p.texts());
}

TEST(Address, EncodesWhatIsNotPlainText) {
  ParamSet p(makeStep("10.2")->params());
  p.set("normal_map", "/tmp/a b&c=d#e.png");
  const std::string text = formatAddress("10.2", p);
  EXPECT_EQ(text.find(' '), std::string::npos);
  EXPECT_EQ(text.find('#', 1), std::string::npos);
  EXPECT_EQ(parseAddress(text).values.at(0).second, "/tmp/a b&c=d#e.png");
}

}  // namespace
}  // namespace cglab
