// The languages of what students read: English and Chinese. English is the source text, in the code where it
// is used; each folder's text.toml (docs/architecture.md, "Languages") gives every parameter and choice a
// display name and a meaning in both languages, and every other English text its Chinese. The catalogues are
// compiled into the binary (cmake/embed_text.cmake), so a build never runs without them.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cglab {

struct ParamDecl;

enum class Lang { En, Zh };
Lang language();
void setLanguage(Lang l);
// The language `l` while this lives, then the one before (a document written in one language, a test).
class ScopedLanguage {
 public:
  explicit ScopedLanguage(Lang l) : before_(language()) { setLanguage(l); }
  ~ScopedLanguage() { setLanguage(before_); }
  ScopedLanguage(const ScopedLanguage&) = delete;
  ScopedLanguage& operator=(const ScopedLanguage&) = delete;

 private:
  Lang before_;
};
// $CGLAB_LANG (zh or en) where set; else zh where the locale says Chinese (LC_ALL, else LC_MESSAGES, else LANG,
// else LANGUAGE begins with "zh"); else en.
Lang languageFromEnvironment();
// Whether someone chose the language: $CGLAB_LANG (`--lang` sets it) or a locale other than C/POSIX. Where
// none did (Gradescope grades without a locale), a course's own language may apply (an assignment's).
bool languageChosen();
// "zh" or "en"; an InputError otherwise.
Lang parseLanguage(const std::string& text);
const char* languageCode(Lang l);

// The text to show for an English text: itself in English, its Chinese in Chinese. A text the catalogues lack
// shows in English, and is remembered (untranslated()), so tests find it.
const std::string& tr(const std::string& en);
// A printf format translated: the catalogue's Chinese keeps the English specifiers, in order (a test checks).
template <class... T>
std::string trf(const std::string& fmt, T... v);

struct Bilingual {
  std::string en, zh;
  const std::string& shown() const { return language() == Lang::Zh && !zh.empty() ? zh : en; }  // en where zh lacks
};
// A parameter's display name ("STEP/name" before the plain name), a choice's display name and meaning.
std::optional<Bilingual> paramLabel(const std::string& step, const std::string& name);
struct ChoiceText {
  Bilingual name, meaning;
};
std::optional<ChoiceText> choiceText(const std::string& step, const std::string& param, const std::string& choice);
// The Chinese of an English text, when a catalogue has it.
std::optional<std::string> chinese(const std::string& en);

// What the panel shows, in the current language: "凸起高度" (falls back to the name), the meaning.
std::string shownLabel(const std::string& step, const ParamDecl& d);
std::string shownChoice(const std::string& step, const ParamDecl& d, size_t k);
std::string shownChoiceMeaning(const std::string& step, const ParamDecl& d, size_t k);

// A step's title, "English (中文)", the language shown first: "中文 (English)" under zh.
std::string shownTitle(const std::string& title);
// The same title where one language is wanted throughout (the grader's report): under zh its Chinese alone.
std::string chineseTitleOrWhole(const std::string& title);

// The columns a UTF-8 text takes in a terminal: an East Asian wide or fullwidth character (Unicode's
// East_Asian_Width W or F: CJK, kana, hangul, fullwidth forms) takes two, any other one.
size_t displayWidth(const std::string& utf8);
// The text followed by spaces up to `columns` display columns (none when it is that wide already).
std::string padded(const std::string& utf8, size_t columns);

// English texts asked for in Chinese that no catalogue has, since the program started.
const std::set<std::string>& untranslated();
// The folders whose catalogues this program holds ("common/grade", "chapters/10_surface_detail").
std::vector<std::string> catalogueNames();
// Every text of every catalogue, both languages: the glyphs the panel's font must have.
std::vector<std::string> catalogueTexts();
// The problems of the catalogues (a malformed entry, specifiers that differ); empty when sound.
std::vector<std::string> catalogueProblems();

// A catalogue compiled in: its folder's name and its TOML text (cmake/embed_text.cmake writes these).
struct TextCatalogue {
  TextCatalogue(const char* name, const char* toml);
};

std::string formatText(const char* fmt, ...);  // vsnprintf into a string
template <class... T>
std::string trf(const std::string& fmt, T... v) {
  return formatText(tr(fmt).c_str(), v...);
}

}  // namespace cglab
