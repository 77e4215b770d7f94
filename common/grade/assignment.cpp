#include "common/grade/assignment.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "common/commands/cli.h"
#include "common/commands/headless.h"
#include "common/lesson/toml_text.h"
#include "common/gl/program.h"
#include "common/i18n/text.h"
#include "common/params/numbers.h"

namespace cglab::grade {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(trf("cannot read '%s'; check that it exists", p.string().c_str()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& p, const std::string& text, bool executable = false) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  if (executable) fs::permissions(p, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                                  fs::perm_options::add);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// Everything that reads a node says where it stands: assignment.toml:LINE.
struct Reader {
  fs::path file;
  std::string at(const toml::node& n) const {
    return file.string() + ":" + std::to_string(n.source().begin.line);
  }
  std::string str(const toml::table& t, const char* key, const std::string& fallback = {}, bool required = false) const {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) throw InputError(trf("%s: missing `%s`; add %s = \"...\"", at(t).c_str(), key, key));
      return fallback;
    }
    if (!n->is_string()) throw InputError(trf("%s: `%s` must be a string", at(*n).c_str(), key));
    return n->as_string()->get();
  }
  double num(const toml::table& t, const char* key, double fallback) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (auto v = n->value<double>()) return *v;
    throw InputError(trf("%s: `%s` must be a number", at(*n).c_str(), key));
  }
  std::vector<std::string> strings(const toml::table& t, const char* key) const {
    std::vector<std::string> v;
    const toml::node* n = t.get(key);
    if (!n) return v;
    if (!n->is_array()) throw InputError(trf("%s: `%s` must be an array of strings", at(*n).c_str(), key));
    for (const auto& e : *n->as_array()) {
      if (!e.is_string()) throw InputError(trf("%s: `%s` must hold strings only", at(e).c_str(), key));
      v.push_back(e.as_string()->get());
    }
    return v;
  }
  const toml::array& tables(const toml::table& t, const char* key) const {
    const toml::node* n = t.get(key);
    if (!n || !n->is_array_of_tables() || n->as_array()->empty())
      throw InputError(trf("%s: no [[%s]] entries; add at least one", file.string().c_str(), key));
    return *n->as_array();
  }
  // A [thresholds] table on top of `base`; an unknown key is a typo, not something to ignore.
  Thresholds thresholds(const toml::node* n, Thresholds t) const {
    if (!n) return t;
    if (!n->is_table()) throw InputError(trf("%s: `thresholds` must be a table", at(*n).c_str()));
    const toml::table& tab = *n->as_table();
    static const std::set<std::string> known = {"levels",     "max_angle_deg", "length_tol", "full_share",
                                                "zero_share", "full_psnr",     "zero_psnr"};
    for (const auto& [k, v] : tab)
      if (!known.count(std::string(k.str())))
        throw InputError(trf("%s: unknown threshold `%s`; known: levels, max_angle_deg, length_tol, full_share, "
                             "zero_share, full_psnr, zero_psnr", at(v).c_str(), std::string(k.str()).c_str()));
    t.levels = int(num(tab, "levels", t.levels));
    t.maxAngleDeg = num(tab, "max_angle_deg", t.maxAngleDeg);
    t.lengthTol = num(tab, "length_tol", t.lengthTol);
    t.fullShare = num(tab, "full_share", t.fullShare);
    t.zeroShare = num(tab, "zero_share", t.zeroShare);
    t.fullPsnr = num(tab, "full_psnr", t.fullPsnr);
    t.zeroPsnr = num(tab, "zero_psnr", t.zeroPsnr);
    if (t.levels < 0 || t.levels > 254 || !(t.maxAngleDeg > 0) || !(t.lengthTol > 0) || !(t.fullShare >= 0) ||
        !(t.zeroShare > t.fullShare) || t.zeroShare > 1 || !(t.fullPsnr > t.zeroPsnr))
      throw InputError(trf("%s: thresholds out of order; need levels 0..254, max_angle_deg > 0, length_tol > 0, "
                           "0 <= full_share < zero_share <= 1, zero_psnr < full_psnr", at(*n).c_str()));
    return t;
  }
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> v;
  for (std::string w; in >> w;) v.push_back(w);
  return v;
}

GradeTest readTest(const Reader& r, const toml::table& t, const Assignment& a, const Thresholds& base) {
  GradeTest g;
  g.id = r.str(t, "id", "", true);
  g.name = {r.str(t, "name", g.id), r.str(t, "name_zh")};
  g.hint = {r.str(t, "hint"), r.str(t, "hint_zh")};
  if (!std::regex_match(g.id, std::regex("[a-z0-9_]+")))
    throw InputError(trf("%s: test id '%s' must be lower-case letters, digits and _ (it names files)", r.at(t).c_str(),
                         g.id.c_str()));
  g.points = r.num(t, "points", 0);
  if (!(g.points > 0)) throw InputError(trf("%s: test '%s' needs points > 0", r.at(t).c_str(), g.id.c_str()));
  for (const auto& c : r.strings(t, "compare")) {
    if (c == "color") g.color = true;
    else if (c == "normal") g.normal = true;
    else
      throw InputError(trf("%s: test '%s': compare '%s'; give \"color\" and/or \"normal\"", r.at(t).c_str(), g.id.c_str(),
                           c.c_str()));
  }
  if (!g.color && !g.normal)
    throw InputError(trf("%s: test '%s' compares nothing; add compare = [\"normal\", \"color\"]", r.at(t).c_str(), g.id.c_str()));
  g.setTexts = r.strings(t, "sets");
  if (g.setTexts.empty()) g.setTexts = {""};  // the step's defaults
  for (const auto& text : g.setTexts) {
    g.sets.push_back(words(text));
    try {
      prepare(a.step, g.sets.back());
    } catch (const InputError& e) {
      throw InputError(trf("%s: test '%s', set \"%s\": %s", r.at(t).c_str(), g.id.c_str(), text.c_str(), e.what()));
    }
  }
  g.limits = r.thresholds(t.get("thresholds"), base);
  return g;
}

// A text of ours in both languages, the Chinese from the catalogue (common/grade/text.toml).
Bilingual bothLanguages(const std::string& en) { return {en, chinese(en).value_or(en)}; }

// The kit's scripts find cglab on PATH, else this build's binary; CGLAB=... overrides both. Where there is
// none, they say so in the student's language (the locale's, else the course's). `what`: their purpose.
std::string scriptHeader(const Assignment& a, const Bilingual& what) {
  const Bilingual pathHint = bothLanguages("Set CGLAB=/path/to/cglab if cglab is not on your PATH.");
  const Bilingual missing = bothLanguages("cglab not found (tried $cglab): install CG Lab, or set CGLAB=/path/to/cglab");
  const std::string zhCase = a.language == "zh" ? "zh*|\"\"" : "zh*";  // no locale: the course's language
  return "#!/bin/sh\n# " + what.zh + "\n# " + what.en + "\n# " + pathHint.zh + "\n# " + pathHint.en +
         "\nhere=$(cd \"$(dirname \"$0\")\" && pwd)\n"
         "cglab=${CGLAB:-$(command -v cglab || echo '" CGLAB_BUILD_DIR "/cglab')}\n"
         "if [ ! -x \"$cglab\" ]; then\n"
         "  case \"${CGLAB_LANG:-${LC_ALL:-${LC_MESSAGES:-${LANG:-}}}}\" in\n"
         "    " + zhCase + ") echo \"" + missing.zh + "\" >&2 ;;\n"
         "    *) echo \"" + missing.en + "\" >&2 ;;\n"
         "  esac\n  exit 2\nfi\n";
}

// Six significant digits, not the shortest text: a share times 100 is not exact in binary (0.07 · 100 =
// 7.000000000000001), and six digits give back the percentage the assignment's author wrote.
std::string percent(double share) {
  std::ostringstream s;
  s << share * 100 << " %";
  return s.str();
}


// The README's last section, from the assignment itself, so it cannot drift from what is graded; in the
// current language.
std::string gradingSection(const Assignment& a) {
  std::ostringstream s;
  s << "\n## " << tr("How it is graded") << "\n\n"
    << trf("`./grade` renders our reference and your shaders on this machine, %dx%d pixels, for each\n"
           "parameter set below (your render may take %s s, or five times as long as ours), and compares them pixel by pixel over the pixels\n"
           "the object covers. A set earns full credit while at most the first share of those pixels fails, none\n"
           "once the second share fails, and a linear part of the credit in between; where colour is compared, its\n"
           "PSNR must also reach the first value (no credit at the second). A test scores its points times the mean\n"
           "of its sets' credit. A shader that does not compile scores 0.\n\n",
           a.width, a.height, shortestText(a.timeLimitS).c_str())
    << tr("| test | points | compares | parameter sets | a pixel fails when | full / no credit |") << "\n"
    << "|---|---|---|---|---|---|\n";
  for (const auto& t : a.tests) {
    std::string sets;
    for (const auto& text : t.setTexts) sets += (sets.empty() ? "" : "<br>") + (text.empty() ? tr("defaults") : "`" + text + "`");
    std::string f;
    if (t.normal)
      f = trf("N is more than %s° off, its length off by more than %s, or one render only covers it",
              shortestText(t.limits.maxAngleDeg).c_str(), shortestText(t.limits.lengthTol).c_str());
    if (t.color) f += (t.normal ? tr("; ") : "") + trf("a colour channel off by more than %d.5/255", t.limits.levels);
    s << "| " << t.name.shown() << " | " << t.points << " | "
      << (t.normal ? t.color ? tr("normal, colour") : tr("normal") : tr("colour")) << " | " << sets << " | " << f << " | "
      << percent(t.limits.fullShare) << " / " << percent(t.limits.zeroShare)
      << (t.color ? "; PSNR " + std::to_string(int(t.limits.fullPsnr)) + " / " + std::to_string(int(t.limits.zeroPsnr)) + " dB" : "")
      << " |\n";
  }
  s << "\n" << tr("The report names a diff image for every test that lost credit: reference | yours | difference\n"
                  "(black: equal, grey: within tolerance, red to yellow: over it, magenta: the silhouette differs,\n"
                  "cyan: NaN or infinity).") << "\n";
  return s.str();
}

void requireEmpty(const fs::path& dir) {
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw InputError(trf("-o %s: exists and is not empty; give a new folder (nothing is overwritten)", dir.string().c_str()));
  fs::create_directories(dir);
}

const std::regex kMarker(R"(^(\s*)//\s*TODO\(([A-Za-z0-9_]+)\)\s+(begin|end)\s*$)");
// Lines of our other shaders that would show a kit what a TODO asks for: in the kit of an assignment with
// TODO(name), the region's lines give way to its `// kit: ` lines, uncommented.
const std::regex kHiddenMarker(R"(^(\s*)//\s*HIDDEN\(([A-Za-z0-9_]+)\)\s+(begin|end)\s*$)");
const std::regex kKitLine(R"(^(\s*)//\s*kit:\s?(.*)$)");

}  // namespace

double Assignment::maxScore() const {
  double s = 0;
  for (const auto& t : tests) s += t.points;
  return s;
}

TodoSplit splitTodos(const std::string& source, const std::string& file) {
  TodoSplit split;
  std::string open;  // the region being read, "" outside
  int n = 0, openedAt = 0;
  for (const auto& line : lines(source)) {
    ++n;
    std::smatch m;
    if (!std::regex_match(line, m, kMarker)) {
      (open.empty() ? split.outside : split.regions[open]).push_back(line);
      continue;
    }
    const std::string name = m[2], where = file + ":" + std::to_string(n);
    if (m[3] == "begin") {
      if (!open.empty())
        throw InputError(trf("%s: TODO(%s) begins inside TODO(%s); end that first", where.c_str(), name.c_str(), open.c_str()));
      if (split.regions.count(name))
        throw InputError(trf("%s: a second TODO(%s) region; names must be unique", where.c_str(), name.c_str()));
      open = name, openedAt = n;
      split.regions[name];
    } else if (name != open) {
      throw InputError(trf("%s: TODO(%s) end without its begin", where.c_str(), name.c_str()));
    } else {
      open.clear();
    }
    split.outside.push_back(line);
  }
  if (!open.empty())
    throw InputError(trf("%s:%d: TODO(%s) begin has no end; add // TODO(%s) end", file.c_str(), openedAt, open.c_str(),
                         open.c_str()));
  return split;
}

std::string starterSource(const Assignment& a, const std::string& file) {
  const fs::path path = gl::shaderRoot() / file;
  const std::string source = readText(path);
  splitTodos(source, path.string());  // well-formed before anything is cut
  std::string out, open;
  for (const auto& line : lines(source)) {
    std::smatch m;
    const bool marker = std::regex_match(line, m, kMarker);
    if (!open.empty() && !marker) continue;  // a line the student writes
    out += line + "\n";
    if (!marker || m[3] == "end") {
      open.clear();
      continue;
    }
    open = m[2];
    const auto todo = std::find_if(a.todos.begin(), a.todos.end(), [&](const Todo& t) { return t.name == open && t.file == file; });
    if (todo == a.todos.end()) continue;  // loadAssignment rejects undeclared regions; starterSource stays total
    // the hint in the course's language first, then in the other
    const bool zhFirst = a.language == "zh";
    for (const std::string* hint : {zhFirst ? &todo->hint.zh : &todo->hint.en, zhFirst ? &todo->hint.en : &todo->hint.zh})
      for (const auto& h : lines(*hint)) out += m[1].str() + "// " + h + "\n";
    for (const auto& p : lines(todo->placeholder)) out += m[1].str() + p + "\n";
  }
  return out;
}

std::vector<std::string> assignmentIds() {
  std::vector<std::string> ids;
  const fs::path root = fs::path(CGLAB_SOURCE_DIR) / "assignments";
  if (fs::is_directory(root))
    for (const auto& e : fs::directory_iterator(root))
      if (fs::exists(e.path() / "assignment.toml")) ids.push_back(e.path().filename().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

namespace {

toml::table parseTomlFile(const fs::path& file) { return parseTomlText(readText(file), file.string()); }

// variants.toml: [[equivalent]] and [[mutant]] tables, each an id and [KIND.regions] of TODO name = lines.
std::vector<Variant> readVariants(const Assignment& a) {
  const fs::path file = a.dir / "variants.toml";
  std::vector<Variant> v;
  if (!fs::exists(file)) return v;
  const toml::table doc = parseTomlFile(file);
  const Reader r{file};
  std::set<std::string> ids;
  for (const std::string kind : {"equivalent", "mutant"}) {
    const toml::node* list = doc.get(kind);
    if (!list) continue;
    if (!list->is_array_of_tables()) throw InputError(trf("%s: `%s` must be [[%s]] tables", r.at(*list).c_str(), kind.c_str(), kind.c_str()));
    for (const auto& node : *list->as_array()) {
      const toml::table& t = *node.as_table();
      Variant var{r.str(t, "id", "", true), kind == "mutant", {}};
      if (!ids.insert(var.id).second) throw InputError(trf("%s: a second variant with id '%s'", r.at(t).c_str(), var.id.c_str()));
      const toml::table* regions = t.get_as<toml::table>("regions");
      if (!regions || regions->empty())
        throw InputError(trf("%s: variant '%s' replaces no region; add [%s.regions] with NAME = the lines in a multi-line string",
                             r.at(t).c_str(), var.id.c_str(), kind.c_str()));
      for (const auto& [name, text] : *regions) {
        const std::string key(name.str());
        if (std::none_of(a.todos.begin(), a.todos.end(), [&](const Todo& todo) { return todo.name == key; }))
          throw InputError(trf("%s: variant '%s' replaces TODO(%s), which %s does not have", r.at(text).c_str(), var.id.c_str(),
                               key.c_str(), a.id.c_str()));
        if (!text.is_string())
          throw InputError(trf("%s: region `%s` must be a string of lines", r.at(text).c_str(), key.c_str()));
        var.regions[key] = text.as_string()->get();
      }
      v.push_back(std::move(var));
    }
  }
  return v;
}

}  // namespace

Assignment loadAssignment(const std::string& idOrPath) {
  // a word without / is an id when the source tree has it, whatever the current folder holds
  const fs::path byId = fs::path(CGLAB_SOURCE_DIR) / "assignments" / idOrPath / "assignment.toml";
  fs::path file = idOrPath;
  if (idOrPath.find('/') == std::string::npos && fs::exists(byId)) file = byId;
  else if (fs::is_directory(file)) file /= "assignment.toml";
  if (!fs::exists(file)) {
    std::string known;
    for (const auto& id : assignmentIds()) known += (known.empty() ? "" : ", ") + id;
    throw InputError(trf("unknown assignment '%s'; give an id (%s) or a folder with assignment.toml", idOrPath.c_str(),
                         known.c_str()));
  }
  const toml::table doc = parseTomlFile(file);
  const Reader r{file};
  Assignment a;
  a.dir = file.parent_path();
  a.id = fs::weakly_canonical(a.dir).filename().string();
  a.step = r.str(doc, "step", "", true);
  try {
    const auto step = makeStep(a.step);
    a.title = r.str(doc, "title", step->info().title);
    a.language = r.str(doc, "language");
    if (!a.language.empty()) parseLanguage(a.language);  // zh or en, else an InputError naming them
    const auto aovs = step->aovs();
    if (std::find(aovs.begin(), aovs.end(), "normal") == aovs.end())
      throw InputError(trf("step %s writes no `normal` AOV, which grading compares", a.step.c_str()));
  } catch (const InputError& e) {
    throw InputError(r.at(doc) + ": " + e.what());
  }
  if (const std::string size = r.str(doc, "size"); !size.empty()) parseSize(size, a.width, a.height);
  a.timeLimitS = r.num(doc, "time_limit_s", a.timeLimitS);
  if (!(a.timeLimitS > 0 && a.timeLimitS <= 600)) throw InputError(trf("%s: time_limit_s must be in (0, 600] seconds", file.string().c_str()));
  a.submissionLimitS = r.num(doc, "submission_limit_s", a.submissionLimitS);
  if (!(a.submissionLimitS >= a.timeLimitS && a.submissionLimitS <= 3600))
    throw InputError(trf("%s: submission_limit_s must be from time_limit_s to 3600 seconds", file.string().c_str()));
  a.shaders = r.strings(doc, "shaders");
  a.files = r.strings(doc, "files");
  if (a.shaders.empty() || a.files.empty())
    throw InputError(trf("%s: name the step's shaders = [...] and the student's files = [...]", file.string().c_str()));
  for (const auto& s : a.shaders)
    if (!fs::exists(gl::shaderRoot() / s))
      throw InputError(trf("%s: shader '%s' not found under %s", file.string().c_str(), s.c_str(),
                           gl::shaderRoot().string().c_str()));
  const auto kit = kitShaders(a);
  std::set<std::string> basenames;
  for (const auto& f : a.files) {
    if (std::find(kit.begin(), kit.end(), f) == kit.end())
      throw InputError(trf("%s: student file '%s' is not among the step's shaders or their includes", file.string().c_str(),
                           f.c_str()));
    if (!basenames.insert(fs::path(f).filename().string()).second)
      throw InputError(trf("%s: two student files named %s; names must be unique", file.string().c_str(),
                           fs::path(f).filename().string().c_str()));
  }

  for (const auto& node : r.tables(doc, "todo")) {
    const toml::table& t = *node.as_table();
    Todo todo{r.str(t, "name", "", true), r.str(t, "file", "", true), {r.str(t, "hint"), r.str(t, "hint_zh")},
              r.str(t, "placeholder")};
    if (!todo.hint.en.empty() && todo.hint.zh.empty()) a.missingChinese.push_back("TODO(" + todo.name + "): hint_zh");
    if (std::find(a.files.begin(), a.files.end(), todo.file) == a.files.end())
      throw InputError(trf("%s: TODO(%s) is in '%s', which is not in files = [...]", r.at(t).c_str(), todo.name.c_str(),
                           todo.file.c_str()));
    a.todos.push_back(todo);
  }
  for (const auto& f : a.files) {  // every declared region is marked, every marked region declared
    const fs::path path = gl::shaderRoot() / f;
    const TodoSplit split = splitTodos(readText(path), path.string());
    for (const auto& region : split.regions) {  // (clang 14 cannot capture a structured binding)
      const std::string& name = region.first;
      if (std::none_of(a.todos.begin(), a.todos.end(), [&](const Todo& t) { return t.name == name && t.file == f; }))
        throw InputError(trf("%s: TODO(%s) is not declared in %s; add a [[todo]]", path.string().c_str(), name.c_str(),
                             file.string().c_str()));
    }
    for (const auto& t : a.todos)
      if (t.file == f && !split.regions.count(t.name))
        throw InputError(trf("%s: TODO(%s) markers are missing from %s; wrap the student's lines in // TODO(%s) begin ... "
                             "// TODO(%s) end", file.string().c_str(), t.name.c_str(), path.string().c_str(),
                             t.name.c_str(), t.name.c_str()));
  }

  const Thresholds base = r.thresholds(doc.get("thresholds"), Thresholds{});
  std::set<std::string> ids;
  for (const auto& node : r.tables(doc, "test")) {
    a.tests.push_back(readTest(r, *node.as_table(), a, base));
    if (!ids.insert(a.tests.back().id).second)
      throw InputError(trf("%s: a second test with id '%s'", r.at(node).c_str(), a.tests.back().id.c_str()));
    const GradeTest& t = a.tests.back();
    if (t.name.zh.empty()) a.missingChinese.push_back(t.id + ": name_zh");
    if (!t.hint.en.empty() && t.hint.zh.empty()) a.missingChinese.push_back(t.id + ": hint_zh");
  }
  if (!fs::exists(a.dir / "README.zh.md")) a.missingChinese.push_back("README.zh.md");
  a.variants = readVariants(a);
  return a;
}

std::vector<std::string> kitShaders(const Assignment& a) {
  std::set<std::string> all;
  for (const auto& stage : a.shaders) {
    std::vector<fs::path> files;
    gl::preprocess(gl::shaderRoot() / stage, "", files);
    for (const auto& f : files) all.insert(f.lexically_relative(gl::shaderRoot()).generic_string());
  }
  return {all.begin(), all.end()};
}

std::string hideAnswers(const Assignment& a, const std::string& source, const std::string& file) {
  std::string out, open;
  int n = 0, openedAt = 0;
  for (const auto& line : lines(source)) {
    ++n;
    std::smatch m;
    if (std::regex_match(line, m, kHiddenMarker)) {
      const std::string where = file + ":" + std::to_string(n);
      if (m[3] == "begin") {
        if (!open.empty())
          throw InputError(trf("%s: HIDDEN(%s) begins inside HIDDEN(%s)", where.c_str(), m[2].str().c_str(), open.c_str()));
        open = m[2], openedAt = n;
      } else if (m[2] != open) {
        throw InputError(trf("%s: HIDDEN(%s) end without its begin", where.c_str(), m[2].str().c_str()));
      } else {
        open.clear();
      }
      continue;
    }
    const bool hides = !open.empty() && std::any_of(a.todos.begin(), a.todos.end(), [&](const Todo& t) { return t.name == open; });
    if (!hides) {
      out += line + "\n";
    } else if (std::regex_match(line, m, kKitLine)) {
      out += m[1].str() + m[2].str() + "\n";
    }
  }
  if (!open.empty()) throw InputError(trf("%s:%d: HIDDEN(%s) begin has no end", file.c_str(), openedAt, open.c_str()));
  return out;
}

void writeKit(const Assignment& a, const fs::path& dir) {
  requireEmpty(dir);
  for (const auto& f : kitShaders(a)) {
    const bool student = std::find(a.files.begin(), a.files.end(), f) != a.files.end();
    writeText(dir / "shaders" / f, hideAnswers(a, student ? starterSource(a, f) : readText(gl::shaderRoot() / f),
                                               (gl::shaderRoot() / f).string()));
  }
  // README.md in the course's language, the other language's beside it (README.en.md or README.zh.md)
  for (const Lang l : {Lang::En, Lang::Zh}) {
    const ScopedLanguage in(l);  // the kit's documents in one language, whatever the command's
    const bool courses = std::string(languageCode(l)) == (a.language.empty() ? "en" : a.language);
    const std::string name = courses ? "README.md" : std::string("README.") + languageCode(l) + ".md";
    writeText(dir / name, readText(a.dir / (l == Lang::Zh ? "README.zh.md" : "README.md")) + gradingSection(a));
  }
  const char* runPurpose = "Step %s in a window with the shaders of this folder: ./run [--set name=value]...";
  writeText(dir / "run",
            scriptHeader(a, {formatText(runPurpose, a.step.c_str()), formatText(chinese(runPurpose).value_or(runPurpose).c_str(), a.step.c_str())}) +
                "CGLAB_SHADER_DIR=\"$here/shaders\" exec \"$cglab\" run " + a.step + " \"$@\"\n",
            true);
  writeText(dir / "grade",
            scriptHeader(a, bothLanguages("Grades this folder as the course's grader will: ./grade (report and diff images in results/)")) +
                "mkdir -p \"$here/results\"\nexec env -u CGLAB_SHADER_DIR \"$cglab\" grade " + a.id +
                " \"$here\" -o \"$here/results/results.json\"\n",
            true);
}

void writeSolution(const Assignment& a, const fs::path& dir) {
  requireEmpty(dir);
  for (const auto& f : a.files) writeText(dir / "shaders" / f, readText(gl::shaderRoot() / f));
}

void writeVariant(const Assignment& a, const Variant& v, const fs::path& dir) {
  requireEmpty(dir);
  for (const auto& f : a.files) {
    std::string out, open;  // open: the region being replaced
    for (const auto& line : lines(readText(gl::shaderRoot() / f))) {
      std::smatch m;
      const bool marker = std::regex_match(line, m, kMarker);
      if (!open.empty() && !marker) continue;  // a reference line the variant replaces
      out += line + "\n";
      open.clear();
      if (marker && m[3] == "begin" && v.regions.count(m[2])) out += v.regions.at(m[2]), open = m[2];
    }
    writeText(dir / "shaders" / f, out);
  }
}

const Variant& findVariant(const Assignment& a, const std::string& id) {
  for (const auto& v : a.variants)
    if (v.id == id) return v;
  std::string known;
  for (const auto& v : a.variants) known += (known.empty() ? "" : ", ") + v.id;
  throw InputError(trf("assignment %s has no variant '%s'; its variants: %s", a.id.c_str(), id.c_str(), known.c_str()));
}

std::map<std::string, fs::path> findSubmittedFiles(const Assignment& a, const fs::path& dir,
                                                   std::vector<std::string>& problems) {
  std::map<std::string, fs::path> found;
  std::map<std::string, std::vector<fs::path>> byName;  // every regular file under dir, links left out
  std::error_code ec;
  size_t files = 0;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (!it->is_symlink() && it->is_regular_file()) {
      if (++files > kMaxSubmissionFiles) {
        problems.push_back(trf("your submission holds more than %d files; upload only your shader files", int(kMaxSubmissionFiles)));
        return found;
      }
      byName[it->path().filename().string()].push_back(it->path());
    }
  for (const auto& f : a.files) {
    const std::string name = fs::path(f).filename().string();
    const auto& candidates = byName[name];
    const fs::path inKit = dir / "shaders" / f;
    if (std::find(candidates.begin(), candidates.end(), inKit) != candidates.end())
      found[f] = inKit;
    else if (candidates.size() == 1)
      found[f] = candidates[0];
    else if (candidates.empty())
      problems.push_back(trf("%s is missing from your submission; upload your %s (the kit's shaders/%s)", name.c_str(),
                             name.c_str(), f.c_str()));
    else
      problems.push_back(trf("your submission holds %zu files named %s; upload only one", candidates.size(), name.c_str()));
  }
  for (auto it = found.begin(); it != found.end();) {
    const std::uintmax_t bytes = fs::file_size(it->second, ec);
    if (!ec && bytes <= kMaxShaderBytes) {
      ++it;
      continue;
    }
    const std::string size = ec ? tr("unreadable") : std::to_string(bytes / 1024) + " KiB";
    problems.push_back(trf("%s is %s; a shader is at most %d KiB: upload the shader itself",
                           it->second.filename().string().c_str(), size.c_str(), int(kMaxShaderBytes / 1024)));
    it = found.erase(it);
  }
  // An #include may name only files of the shader tree: no absolute path, no way out with ..
  static const std::regex include(R"(^\s*#\s*include\s+"([^"]*)\")");
  for (const auto& [f, path] : found) {
    int n = 0;
    for (const auto& line : lines(readText(path))) {
      ++n;
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      const fs::path target = fs::path(m[1].str()).lexically_normal();
      if (target.is_absolute() || target.empty() || *target.begin() == "..")
        problems.push_back(trf("%s:%d: #include \"%s\" leaves the shader folder; include only the course's files, e.g. "
                               "\"common/safe.glsl\"", fs::path(f).filename().string().c_str(), int(n), m[1].str().c_str()));
    }
  }
  return found;
}

}  // namespace cglab::grade
