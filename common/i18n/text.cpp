#include "common/i18n/text.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>

#include <toml++/toml.h>

#include "common/params/params.h"

namespace cglab {

namespace {

struct Catalogue {
  std::map<std::string, Bilingual> labels;    // "a", "10.2/view"
  std::map<std::string, ChoiceText> choices;  // "variant.lecture", "10.2/view.normal"
  std::map<std::string, std::string> zh;      // English -> Chinese
  std::vector<std::string> problems;
};

std::vector<std::pair<const char*, const char*>>& registered() {
  static std::vector<std::pair<const char*, const char*>> r;
  return r;
}

// The printf specifiers of a text, in order: a translation must keep them.
std::vector<std::string> specifiers(const std::string& s) {
  // no space flag: prose such as "1 % of the relief" is not a specifier
  static const std::regex spec("%[-+#0]*[0-9]*(\\.[0-9]+)?(l|ll|z|h)?[a-zA-Z%]");
  std::vector<std::string> v;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), spec); it != std::sregex_iterator(); ++it) v.push_back(it->str());
  return v;
}

std::optional<std::vector<std::string>> strings(const toml::node& n, size_t count) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != count) return std::nullopt;
  std::vector<std::string> v;
  for (const auto& e : *a) {
    const auto s = e.value<std::string>();
    if (!s || s->empty()) return std::nullopt;
    v.push_back(*s);
  }
  return v;
}

Catalogue load() {
  Catalogue c;
  for (const auto& [name, text] : registered()) {
    const std::string where = std::string(name) + "/text.toml";
    toml::table doc;
    try {
      doc = toml::parse(text, where);
    } catch (const toml::parse_error& e) {
      c.problems.push_back(where + ": " + std::string(e.description()));
      continue;
    }
    for (const auto& [section, node] : doc)
      if (section != "labels" && section != "choices" && section != "zh")
        c.problems.push_back(where + ": unknown section [" + std::string(section.str()) + "]");
    if (const toml::table* t = doc["labels"].as_table())
      for (const auto& [k, n] : *t) {
        const auto v = strings(n, 2);
        if (!v) c.problems.push_back(where + ": labels." + std::string(k.str()) + " must be [English, Chinese]");
        else if (!c.labels.emplace(std::string(k.str()), Bilingual{(*v)[0], (*v)[1]}).second)
          c.problems.push_back(where + ": label " + std::string(k.str()) + " given twice");
      }
    if (const toml::table* t = doc["choices"].as_table())
      for (const auto& [k, n] : *t) {
        const auto v = strings(n, 4);
        if (!v) c.problems.push_back(where + ": choices." + std::string(k.str()) +
                                     " must be [English name, Chinese name, English meaning, Chinese meaning]");
        else if (!c.choices.emplace(std::string(k.str()), ChoiceText{{(*v)[0], (*v)[1]}, {(*v)[2], (*v)[3]}}).second)
          c.problems.push_back(where + ": choice " + std::string(k.str()) + " given twice");
      }
    if (const toml::table* t = doc["zh"].as_table())
      for (const auto& [k, n] : *t) {
        const std::string en(k.str());
        const auto zh = n.value<std::string>();
        if (!zh || zh->empty()) c.problems.push_back(where + ": zh.\"" + en + "\" must be a non-empty string");
        else if (specifiers(en) != specifiers(*zh))
          c.problems.push_back(where + ": the Chinese of \"" + en + "\" must keep its printf specifiers, in order");
        else if (!c.zh.emplace(en, *zh).second && c.zh.at(en) != *zh)
          c.problems.push_back(where + ": \"" + en + "\" translated twice, differently");
      }
  }
  return c;
}

const Catalogue& catalogue() {
  static const Catalogue c = load();
  return c;
}

Lang& current() {
  static Lang l = languageFromEnvironment();
  return l;
}

std::set<std::string>& missing() {
  static std::set<std::string> m;
  return m;
}

}  // namespace

TextCatalogue::TextCatalogue(const char* name, const char* toml) { registered().emplace_back(name, toml); }

Lang language() { return current(); }
void setLanguage(Lang l) { current() = l; }

Lang languageFromEnvironment() {
  if (const char* v = std::getenv("CGLAB_LANG"); v && *v) return parseLanguage(v);
  for (const char* var : {"LC_ALL", "LC_MESSAGES", "LANG", "LANGUAGE"})
    if (const char* v = std::getenv(var); v && *v) return std::string(v).rfind("zh", 0) == 0 ? Lang::Zh : Lang::En;
  return Lang::En;
}

bool languageChosen() {
  if (const char* v = std::getenv("CGLAB_LANG"); v && *v) return true;
  for (const char* var : {"LC_ALL", "LC_MESSAGES", "LANG", "LANGUAGE"})
    if (const char* v = std::getenv(var); v && *v) {
      const std::string locale(v);
      if (locale != "C" && locale != "POSIX" && locale.rfind("C.", 0) != 0) return true;
    }
  return false;
}

Lang parseLanguage(const std::string& text) {
  if (text == "zh") return Lang::Zh;
  if (text == "en") return Lang::En;
  throw InputError("--lang '" + text + "': give zh (中文) or en (English)");
}

const char* languageCode(Lang l) { return l == Lang::Zh ? "zh" : "en"; }

const std::string& tr(const std::string& en) {
  if (current() == Lang::En || en.empty()) return en;
  const auto& zh = catalogue().zh;
  if (const auto it = zh.find(en); it != zh.end()) return it->second;
  missing().insert(en);
  return en;
}

std::optional<Bilingual> paramLabel(const std::string& step, const std::string& name) {
  const auto& l = catalogue().labels;
  for (const std::string& key : {step + "/" + name, name})
    if (const auto it = l.find(key); it != l.end()) return it->second;
  return std::nullopt;
}

std::optional<ChoiceText> choiceText(const std::string& step, const std::string& param, const std::string& choice) {
  const auto& c = catalogue().choices;
  for (const std::string& key : {step + "/" + param + "." + choice, param + "." + choice})
    if (const auto it = c.find(key); it != c.end()) return it->second;
  return std::nullopt;
}

std::optional<std::string> chinese(const std::string& en) {
  const auto& zh = catalogue().zh;
  if (const auto it = zh.find(en); it != zh.end()) return it->second;
  return std::nullopt;
}

std::string shownLabel(const std::string& step, const ParamDecl& d) {
  if (const auto l = paramLabel(step, d.name)) return l->shown();
  if (current() == Lang::Zh) missing().insert("label " + step + "/" + d.name);
  return d.name;
}

std::string shownChoice(const std::string& step, const ParamDecl& d, size_t k) {
  if (const auto c = choiceText(step, d.name, d.choices.at(k))) return c->name.shown();
  if (current() == Lang::Zh) missing().insert("choice " + step + "/" + d.name + "." + d.choices.at(k));
  return d.choices.at(k);
}

std::string shownChoiceMeaning(const std::string& step, const ParamDecl& d, size_t k) {
  if (const auto c = choiceText(step, d.name, d.choices.at(k))) return c->meaning.shown();
  return "";
}

const std::set<std::string>& untranslated() { return missing(); }

std::vector<std::string> catalogueNames() {
  std::vector<std::string> names;
  for (const auto& r : registered()) names.push_back(r.first);
  return names;
}

std::vector<std::string> catalogueTexts() {
  std::vector<std::string> v;
  const Catalogue& c = catalogue();
  for (const auto& [k, l] : c.labels) v.insert(v.end(), {l.en, l.zh});
  for (const auto& [k, t] : c.choices) v.insert(v.end(), {t.name.en, t.name.zh, t.meaning.en, t.meaning.zh});
  for (const auto& [en, zh] : c.zh) v.insert(v.end(), {en, zh});
  return v;
}

std::vector<std::string> catalogueProblems() { return catalogue().problems; }

std::string formatText(const char* fmt, ...) {
  va_list a, b;
  va_start(a, fmt);
  va_copy(b, a);
  const int n = std::vsnprintf(nullptr, 0, fmt, a);
  va_end(a);
  std::string s(n > 0 ? size_t(n) : 0, '\0');
  if (n > 0) std::vsnprintf(s.data(), s.size() + 1, fmt, b);
  va_end(b);
  return s;
}

namespace {
// A title "English (中文)" as its two languages; nullopt for a title in one language.
std::optional<Bilingual> titleLanguages(const std::string& title) {
  const size_t open = title.rfind(" (");
  if (open == std::string::npos || title.back() != ')') return std::nullopt;
  return Bilingual{title.substr(0, open), title.substr(open + 2, title.size() - open - 3)};
}
}  // namespace

std::string shownTitle(const std::string& title) {
  const auto t = titleLanguages(title);
  return language() == Lang::Zh && t ? t->zh + " (" + t->en + ")" : title;
}

std::string chineseTitleOrWhole(const std::string& title) {
  const auto t = titleLanguages(title);
  return language() == Lang::Zh && t ? t->zh : title;
}

namespace {
// Unicode 15's East_Asian_Width W and F ranges, as far as text here can reach them.
bool wide(char32_t c) {
  static constexpr std::pair<char32_t, char32_t> ranges[] = {
      {0x1100, 0x115F},   {0x2E80, 0x303E},   {0x3041, 0x33FF},   {0x3400, 0x4DBF}, {0x4E00, 0x9FFF},
      {0xA000, 0xA4CF},   {0xAC00, 0xD7A3},   {0xF900, 0xFAFF},   {0xFE10, 0xFE19}, {0xFE30, 0xFE6F},
      {0xFF00, 0xFF60},   {0xFFE0, 0xFFE6},   {0x1F300, 0x1F64F}, {0x1F900, 0x1F9FF}, {0x20000, 0x2FFFD},
      {0x30000, 0x3FFFD}};
  for (const auto& [lo, hi] : ranges)
    if (c >= lo && c <= hi) return true;
  return false;
}
}  // namespace

size_t displayWidth(const std::string& utf8) {
  size_t columns = 0;
  for (size_t i = 0; i < utf8.size();) {
    const unsigned char b = static_cast<unsigned char>(utf8[i]);
    const size_t n = b < 0x80 ? 1 : b >> 5 == 0x6 ? 2 : b >> 4 == 0xE ? 3 : b >> 3 == 0x1E ? 4 : 1;  // bad bytes: one each
    char32_t c = n == 1 ? b : b & (0x7F >> n);
    for (size_t k = 1; k < n && i + k < utf8.size(); ++k) c = c << 6 | (static_cast<unsigned char>(utf8[i + k]) & 0x3F);
    columns += wide(c) ? 2 : 1;
    i += n;
  }
  return columns;
}

std::string padded(const std::string& utf8, size_t columns) {
  const size_t w = displayWidth(utf8);
  return w >= columns ? utf8 : utf8 + std::string(columns - w, ' ');
}

}  // namespace cglab
