// The two languages (common/i18n/text.h): the catalogues are sound and complete, every parameter and choice
// of every step has a display name and a meaning in English and Chinese, and the locale picks the language.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>

#include "common/lesson/step.h"
#include "common/i18n/text.h"

using namespace cglab;

namespace {

// Sets (or, with nullptr, unsets) an environment variable for the scope, then puts it back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST(Text, CataloguesParseAndKeepTheirPrintfSpecifiers) {
  std::string all;
  for (const auto& p : catalogueProblems()) all += p + "\n";
  EXPECT_TRUE(all.empty()) << all;
  EXPECT_GT(catalogueTexts().size(), 400u) << "the catalogues were not compiled in";
}

// Every text.toml of the tree is compiled into the program (CMakeLists.txt embeds each library's folders' own):
// a catalogue left out would leave its messages in English under zh with no other sign.
TEST(Text, EveryCatalogueOfTheTreeIsCompiledIn) {
  std::set<std::string> inTree;
  for (const char* root : {"common", "chapters"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::filesystem::path(CGLAB_SOURCE_DIR) / root))
      if (e.path().filename() == "text.toml")
        inTree.insert(e.path().parent_path().lexically_relative(CGLAB_SOURCE_DIR).generic_string());
  const std::vector<std::string> names = catalogueNames();
  EXPECT_GE(inTree.size(), 10u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), inTree);
}

TEST(Text, EveryParameterAndChoiceOfEveryStepHasBothLanguages) {
  size_t checked = 0;
  for (const auto& make : steps()) {
    const auto step = make();
    const std::string id = step->info().id;
    for (const auto& d : step->params()) {
      const auto label = paramLabel(id, d.name);
      ASSERT_TRUE(label) << id << " " << d.name << ": no [labels] entry";
      EXPECT_FALSE(label->en.empty() || label->zh.empty()) << id << " " << d.name;
      EXPECT_TRUE(chinese(d.doc)) << id << " " << d.name << ": no Chinese for its doc \"" << d.doc << "\"";
      for (const auto& c : d.choices) {
        const auto t = choiceText(id, d.name, c);
        ASSERT_TRUE(t) << id << " " << d.name << "." << c << ": no [choices] entry";
        EXPECT_FALSE(t->name.en.empty() || t->name.zh.empty() || t->meaning.en.empty() || t->meaning.zh.empty());
        ++checked;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 150u);
}

TEST(Text, ChineseIsShownUnderAChineseLocaleAndByChoice) {
  ScopedEnv cglab("CGLAB_LANG", nullptr), all("LC_ALL", nullptr), messages("LC_MESSAGES", nullptr),
      language("LANGUAGE", nullptr);
  {
    ScopedEnv lang("LANG", "zh_CN.UTF-8");
    EXPECT_EQ(languageFromEnvironment(), Lang::Zh);
  }
  {
    ScopedEnv lang("LANG", "zh_TW.UTF-8"), lc("LC_ALL", "en_US.UTF-8");  // LC_ALL wins
    EXPECT_EQ(languageFromEnvironment(), Lang::En);
  }
  {
    ScopedEnv lang("LANG", "C.UTF-8"), chosen("CGLAB_LANG", "zh");  // CGLAB_LANG wins
    EXPECT_EQ(languageFromEnvironment(), Lang::Zh);
  }
  ScopedEnv none("LANG", nullptr);
  EXPECT_EQ(languageFromEnvironment(), Lang::En);
  EXPECT_EQ(parseLanguage("zh"), Lang::Zh);
  EXPECT_THROW(parseLanguage("fr"), InputError);
}

// A translated printf format formats the same values: the Chinese keeps the specifiers, in order.
TEST(Text, TranslatedFormatsFormatTheSameValues) {
  ScopedLanguage zh(Lang::Zh);
  const std::string s = trf("%.2f %% of %u fragments", 12.345, 678u);
  EXPECT_NE(s.find("12.35"), std::string::npos) << s;
  EXPECT_NE(s.find("678"), std::string::npos) << s;
  EXPECT_NE(s, formatText("%.2f %% of %u fragments", 12.345, 678u)) << "not translated";
  EXPECT_EQ(untranslated().count("%.2f %% of %u fragments"), 0u);
  setLanguage(Lang::En);
  EXPECT_EQ(trf("%.2f %% of %u fragments", 12.345, 678u), "12.35 % of 678 fragments");
}

// An error names the parameter in the student's language, with the value and the range as given.
TEST(Text, ParameterErrorsInChinese) {
  ScopedLanguage zh(Lang::Zh);
  ParamSet p({ParamDecl::real("a", 0.25, -2, 2, "", "height of the bumps: amplitude added to each normal component")});
  try {
    p.set("a=7");
    FAIL() << "7 is out of range";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("参数 'a'"), std::string::npos) << m;
    EXPECT_NE(m.find("超出范围"), std::string::npos) << m;
    EXPECT_NE(m.find("[-2, 2]"), std::string::npos) << m;
  }
}

// Terminal columns: a CJK character, a kana and a fullwidth form take two, ASCII, Latin-1 and the symbols of
// our texts (°, ×, ·, …) one; padding counts in those columns.
TEST(Text, DisplayWidthCountsWideCharactersTwice) {
  EXPECT_EQ(displayWidth("terrain_heightmap"), 17u);
  EXPECT_EQ(displayWidth("地形高度贴图"), 12u);
  EXPECT_EQ(displayWidth("かなＡ"), 6u);
  EXPECT_EQ(displayWidth("45° × 2 · …"), 11u);
  EXPECT_EQ(displayWidth(""), 0u);
  EXPECT_EQ(padded("凸起", 6), "凸起  ");
  EXPECT_EQ(padded("abc", 2), "abc");
}

// The title shows the panel's language first.
TEST(Text, TitlesShowTheLanguageShownFirst) {
  setLanguage(Lang::Zh);
  EXPECT_EQ(shownTitle("Parallax occlusion mapping (视差遮蔽贴图)"), "视差遮蔽贴图 (Parallax occlusion mapping)");
  EXPECT_EQ(shownTitle("A title without Chinese"), "A title without Chinese");
  setLanguage(Lang::En);
  EXPECT_EQ(shownTitle("Parallax occlusion mapping (视差遮蔽贴图)"), "Parallax occlusion mapping (视差遮蔽贴图)");
}
