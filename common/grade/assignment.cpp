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

namespace cglab::grade {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError("cannot read '" + p.string() + "'; check that it exists");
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
      if (required) throw InputError(at(t) + ": missing `" + key + "`; add " + key + " = \"...\"");
      return fallback;
    }
    if (!n->is_string()) throw InputError(at(*n) + ": `" + key + "` must be a string");
    return n->as_string()->get();
  }
  double num(const toml::table& t, const char* key, double fallback) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (auto v = n->value<double>()) return *v;
    throw InputError(at(*n) + ": `" + key + "` must be a number");
  }
  std::vector<std::string> strings(const toml::table& t, const char* key) const {
    std::vector<std::string> v;
    const toml::node* n = t.get(key);
    if (!n) return v;
    if (!n->is_array()) throw InputError(at(*n) + ": `" + key + "` must be an array of strings");
    for (const auto& e : *n->as_array()) {
      if (!e.is_string()) throw InputError(at(e) + ": `" + key + "` must hold strings only");
      v.push_back(e.as_string()->get());
    }
    return v;
  }
  const toml::array& tables(const toml::table& t, const char* key) const {
    const toml::node* n = t.get(key);
    if (!n || !n->is_array_of_tables() || n->as_array()->empty())
      throw InputError(file.string() + ": no [[" + key + "]] entries; add at least one");
    return *n->as_array();
  }
  // A [thresholds] table on top of `base`; an unknown key is a typo, not something to ignore.
  Thresholds thresholds(const toml::node* n, Thresholds t) const {
    if (!n) return t;
    if (!n->is_table()) throw InputError(at(*n) + ": `thresholds` must be a table");
    const toml::table& tab = *n->as_table();
    static const std::set<std::string> known = {"levels",     "max_angle_deg", "length_tol", "full_share",
                                                "zero_share", "full_psnr",     "zero_psnr"};
    for (const auto& [k, v] : tab)
      if (!known.count(std::string(k.str())))
        throw InputError(at(v) + ": unknown threshold `" + std::string(k.str()) +
                         "`; known: levels, max_angle_deg, length_tol, full_share, zero_share, full_psnr, zero_psnr");
    t.levels = int(num(tab, "levels", t.levels));
    t.maxAngleDeg = num(tab, "max_angle_deg", t.maxAngleDeg);
    t.lengthTol = num(tab, "length_tol", t.lengthTol);
    t.fullShare = num(tab, "full_share", t.fullShare);
    t.zeroShare = num(tab, "zero_share", t.zeroShare);
    t.fullPsnr = num(tab, "full_psnr", t.fullPsnr);
    t.zeroPsnr = num(tab, "zero_psnr", t.zeroPsnr);
    if (t.levels < 0 || t.levels > 254 || !(t.maxAngleDeg > 0) || !(t.lengthTol > 0) || !(t.fullShare >= 0) ||
        !(t.zeroShare > t.fullShare) || t.zeroShare > 1 || !(t.fullPsnr > t.zeroPsnr))
      throw InputError(at(*n) + ": thresholds out of order; need levels 0..254, max_angle_deg > 0, length_tol > 0, "
                       "0 <= full_share < zero_share <= 1, zero_psnr < full_psnr");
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
    throw InputError(r.at(t) + ": test id '" + g.id + "' must be lower-case letters, digits and _ (it names files)");
  g.points = r.num(t, "points", 0);
  if (!(g.points > 0)) throw InputError(r.at(t) + ": test '" + g.id + "' needs points > 0");
  for (const auto& c : r.strings(t, "compare")) {
    if (c == "color") g.color = true;
    else if (c == "normal") g.normal = true;
    else throw InputError(r.at(t) + ": test '" + g.id + "': compare '" + c + "'; give \"color\" and/or \"normal\"");
  }
  if (!g.color && !g.normal) throw InputError(r.at(t) + ": test '" + g.id + "' compares nothing; add compare = [\"normal\", \"color\"]");
  g.setTexts = r.strings(t, "sets");
  if (g.setTexts.empty()) g.setTexts = {""};  // the step's defaults
  for (const auto& text : g.setTexts) {
    g.sets.push_back(words(text));
    try {
      prepare(a.step, g.sets.back());
    } catch (const InputError& e) {
      throw InputError(r.at(t) + ": test '" + g.id + "', set \"" + text + "\": " + e.what());
    }
  }
  g.limits = r.thresholds(t.get("thresholds"), base);
  return g;
}

// The kit's scripts find cglab on PATH, else this build's binary; CGLAB=... overrides both.
std::string scriptHeader(const std::string& what) {
  return "#!/bin/sh\n# " + what + "\n# Set CGLAB=/path/to/cglab if cglab is not on your PATH.\nhere=$(cd \"$(dirname \"$0\")\" && pwd)\n"
         "cglab=${CGLAB:-$(command -v cglab || echo '" CGLAB_BUILD_DIR "/cglab')}\n";
}

std::string percent(double share) {
  std::ostringstream s;
  s << share * 100 << " %";
  return s.str();
}

// The README's last section, from the assignment itself, so it cannot drift from what is graded.
std::string gradingSection(const Assignment& a) {
  std::ostringstream s;
  s << "\n## How it is graded\n\n"
    << "`./grade` renders our reference and your shaders on this machine, " << a.width << "x" << a.height
    << " pixels, for each\nparameter set below (your render may take " << a.timeLimitS
    << " s, or five times as long as ours), and compares them pixel by pixel over the pixels\n"
       "the object covers. A set earns full credit while at most the first share of those pixels fails, none\n"
       "once the second share fails, and a linear part of the credit in between; where colour is compared, its\n"
       "PSNR must also reach the first value (no credit at the second). A test scores its points times the mean\n"
       "of its sets' credit. A shader that does not compile scores 0.\n\n"
    << "| test | points | compares | parameter sets | a pixel fails when | full / no credit |\n"
    << "|---|---|---|---|---|---|\n";
  for (const auto& t : a.tests) {
    std::string sets;
    for (const auto& text : t.setTexts) sets += (sets.empty() ? "" : "<br>") + (text.empty() ? "defaults" : "`" + text + "`");
    std::ostringstream f;
    if (t.normal)
      f << "N is more than " << t.limits.maxAngleDeg << "° off, its length off by more than " << t.limits.lengthTol
        << ", or one render only covers it";
    if (t.color) f << (t.normal ? "; " : "") << "a colour channel off by more than " << t.limits.levels << ".5/255";
    s << "| " << t.name.en << " | " << t.points << " | " << (t.normal ? t.color ? "normal, colour" : "normal" : "colour")
      << " | " << sets << " | " << f.str() << " | " << percent(t.limits.fullShare) << " / " << percent(t.limits.zeroShare)
      << (t.color ? "; PSNR " + std::to_string(int(t.limits.fullPsnr)) + " / " + std::to_string(int(t.limits.zeroPsnr)) + " dB" : "")
      << " |\n";
  }
  s << "\nThe report names a diff image for every test that lost credit: reference | yours | difference\n"
       "(black: equal, grey: within tolerance, red to yellow: over it, magenta: the silhouette differs,\n"
       "cyan: NaN or infinity).\n";
  return s.str();
}

void requireEmpty(const fs::path& dir) {
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw InputError("-o " + dir.string() + ": exists and is not empty; give a new folder (nothing is overwritten)");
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
      if (!open.empty()) throw InputError(where + ": TODO(" + name + ") begins inside TODO(" + open + "); end that first");
      if (split.regions.count(name)) throw InputError(where + ": a second TODO(" + name + ") region; names must be unique");
      open = name, openedAt = n;
      split.regions[name];
    } else if (name != open) {
      throw InputError(where + ": TODO(" + name + ") end without its begin");
    } else {
      open.clear();
    }
    split.outside.push_back(line);
  }
  if (!open.empty())
    throw InputError(file + ":" + std::to_string(openedAt) + ": TODO(" + open + ") begin has no end; add // TODO(" + open + ") end");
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
    for (const auto& h : lines(todo->hint)) out += m[1].str() + "// " + h + "\n";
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
    if (!list->is_array_of_tables()) throw InputError(r.at(*list) + ": `" + kind + "` must be [[" + kind + "]] tables");
    for (const auto& node : *list->as_array()) {
      const toml::table& t = *node.as_table();
      Variant var{r.str(t, "id", "", true), kind == "mutant", {}};
      if (!ids.insert(var.id).second) throw InputError(r.at(t) + ": a second variant with id '" + var.id + "'");
      const toml::table* regions = t.get_as<toml::table>("regions");
      if (!regions || regions->empty())
        throw InputError(r.at(t) + ": variant '" + var.id + "' replaces no region; add [" + kind +
                         ".regions] with NAME = the lines in a multi-line string");
      for (const auto& [name, text] : *regions) {
        const std::string key(name.str());
        if (std::none_of(a.todos.begin(), a.todos.end(), [&](const Todo& todo) { return todo.name == key; }))
          throw InputError(r.at(text) + ": variant '" + var.id + "' replaces TODO(" + key + "), which " + a.id + " does not have");
        if (!text.is_string()) throw InputError(r.at(text) + ": region `" + key + "` must be a string of lines");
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
    throw InputError("unknown assignment '" + idOrPath + "'; give an id (" + known + ") or a folder with assignment.toml");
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
      throw InputError("step " + a.step + " writes no `normal` AOV, which grading compares");
  } catch (const InputError& e) {
    throw InputError(r.at(doc) + ": " + e.what());
  }
  if (const std::string size = r.str(doc, "size"); !size.empty()) parseSize(size, a.width, a.height);
  a.timeLimitS = r.num(doc, "time_limit_s", a.timeLimitS);
  if (!(a.timeLimitS > 0 && a.timeLimitS <= 600)) throw InputError(file.string() + ": time_limit_s must be in (0, 600] seconds");
  a.submissionLimitS = r.num(doc, "submission_limit_s", a.submissionLimitS);
  if (!(a.submissionLimitS >= a.timeLimitS && a.submissionLimitS <= 3600))
    throw InputError(file.string() + ": submission_limit_s must be from time_limit_s to 3600 seconds");
  a.shaders = r.strings(doc, "shaders");
  a.files = r.strings(doc, "files");
  if (a.shaders.empty() || a.files.empty())
    throw InputError(file.string() + ": name the step's shaders = [...] and the student's files = [...]");
  for (const auto& s : a.shaders)
    if (!fs::exists(gl::shaderRoot() / s)) throw InputError(file.string() + ": shader '" + s + "' not found under " + gl::shaderRoot().string());
  const auto kit = kitShaders(a);
  std::set<std::string> basenames;
  for (const auto& f : a.files) {
    if (std::find(kit.begin(), kit.end(), f) == kit.end())
      throw InputError(file.string() + ": student file '" + f + "' is not among the step's shaders or their includes");
    if (!basenames.insert(fs::path(f).filename().string()).second)
      throw InputError(file.string() + ": two student files named " + fs::path(f).filename().string() + "; names must be unique");
  }

  for (const auto& node : r.tables(doc, "todo")) {
    const toml::table& t = *node.as_table();
    Todo todo{r.str(t, "name", "", true), r.str(t, "file", "", true), r.str(t, "hint"), r.str(t, "placeholder")};
    if (std::find(a.files.begin(), a.files.end(), todo.file) == a.files.end())
      throw InputError(r.at(t) + ": TODO(" + todo.name + ") is in '" + todo.file + "', which is not in files = [...]");
    a.todos.push_back(todo);
  }
  for (const auto& f : a.files) {  // every declared region is marked, every marked region declared
    const fs::path path = gl::shaderRoot() / f;
    const TodoSplit split = splitTodos(readText(path), path.string());
    for (const auto& region : split.regions) {  // (clang 14 cannot capture a structured binding)
      const std::string& name = region.first;
      if (std::none_of(a.todos.begin(), a.todos.end(), [&](const Todo& t) { return t.name == name && t.file == f; }))
        throw InputError(path.string() + ": TODO(" + name + ") is not declared in " + file.string() + "; add a [[todo]]");
    }
    for (const auto& t : a.todos)
      if (t.file == f && !split.regions.count(t.name))
        throw InputError(file.string() + ": TODO(" + t.name + ") markers are missing from " + path.string() +
                         "; wrap the student's lines in // TODO(" + t.name + ") begin ... // TODO(" + t.name + ") end");
  }

  const Thresholds base = r.thresholds(doc.get("thresholds"), Thresholds{});
  std::set<std::string> ids;
  for (const auto& node : r.tables(doc, "test")) {
    a.tests.push_back(readTest(r, *node.as_table(), a, base));
    if (!ids.insert(a.tests.back().id).second) throw InputError(r.at(node) + ": a second test with id '" + a.tests.back().id + "'");
    const GradeTest& t = a.tests.back();
    if (t.name.zh.empty()) a.missingChinese.push_back(t.id + ": name_zh");
    if (!t.hint.en.empty() && t.hint.zh.empty()) a.missingChinese.push_back(t.id + ": hint_zh");
  }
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
        if (!open.empty()) throw InputError(where + ": HIDDEN(" + m[2].str() + ") begins inside HIDDEN(" + open + ")");
        open = m[2], openedAt = n;
      } else if (m[2] != open) {
        throw InputError(where + ": HIDDEN(" + m[2].str() + ") end without its begin");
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
  if (!open.empty()) throw InputError(file + ":" + std::to_string(openedAt) + ": HIDDEN(" + open + ") begin has no end");
  return out;
}

void writeKit(const Assignment& a, const fs::path& dir) {
  requireEmpty(dir);
  for (const auto& f : kitShaders(a)) {
    const bool student = std::find(a.files.begin(), a.files.end(), f) != a.files.end();
    writeText(dir / "shaders" / f, hideAnswers(a, student ? starterSource(a, f) : readText(gl::shaderRoot() / f),
                                               (gl::shaderRoot() / f).string()));
  }
  writeText(dir / "README.md", readText(a.dir / "README.md") + gradingSection(a));
  writeText(dir / "run",
            scriptHeader("Step " + a.step + " in a window with the shaders of this folder: ./run [--set name=value]...") +
                "CGLAB_SHADER_DIR=\"$here/shaders\" exec \"$cglab\" run " + a.step + " \"$@\"\n",
            true);
  writeText(dir / "grade",
            scriptHeader("Grades this folder as the course's grader will: ./grade (report and diff images in results/)") +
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
  throw InputError("assignment " + a.id + " has no variant '" + id + "'; its variants: " + known);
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
