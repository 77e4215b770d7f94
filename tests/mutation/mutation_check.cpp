// The project's own mutation check (docs/architecture.md, "Testing"): the render tests must fail when a
// step's shader is wrong. A mutants file (tests/mutation/<step>.toml) names the step's render tests and a list
// of wrong shaders, each one replacement of a line or a region of our shaders/, as the assignments' variants
// replace TODO regions. The tests run once against an untouched copy of shaders/ (they must all pass there:
// a kill then means the mutation, not the copy), then once per mutant against a mutated copy. A mutant that
// no test fails fails the check, named; the tests that failed on each mutant are listed.
//
//   mutation_check RENDER_TESTS MUTANTS.toml
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/lesson/toml_text.h"
#include "common/os/process.h"
#include "common/os/temp_dir.h"
#include "common/params/params.h"

namespace fs = std::filesystem;
using namespace cglab;

namespace {

// At least this many mutants a step, the lecture's plausible mistakes (the floor).
constexpr size_t kMinMutants = 5;

struct Mutant {
  std::string id, why, file, replace, with;  // file: relative to shaders/; `replace` occurs there once
};

struct MutantsFile {
  std::string step, tests;  // tests: the gtest filter of the step's render tests
  std::vector<Mutant> mutants;
};

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t occurrences(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

std::string text(const toml::table& t, const std::string& key, const std::string& where) {
  const auto v = t[key].value<std::string>();
  if (!v || v->empty()) throw InputError(where + ": `" + key + "` is missing or empty; give it as a string");
  return *v;
}

// The file read and checked whole against the source tree's shaders/: every replaced text is there exactly
// once, so a mutant cannot go stale silently when a shader is edited.
MutantsFile load(const fs::path& path, const fs::path& shaders) {
  const toml::table doc = parseTomlText(readText(path), path.string());
  MutantsFile f{text(doc, "step", path.string()), text(doc, "tests", path.string()), {}};
  const toml::array* list = doc["mutant"].as_array();
  if (!list) throw InputError(path.string() + ": no [[mutant]] tables; add the step's mutants");
  std::set<std::string> ids;
  for (const auto& node : *list) {
    const toml::table* t = node.as_table();
    if (!t) throw InputError(path.string() + ": `mutant` must be an array of tables ([[mutant]])");
    const std::string where = path.string() + ": mutant " + std::to_string(f.mutants.size() + 1);
    Mutant m{text(*t, "id", where), text(*t, "why", where), text(*t, "file", where), text(*t, "replace", where), ""};
    const std::string name = path.string() + ": mutant " + m.id;
    const auto with = (*t)["with"].value<std::string>();  // may be empty: a line dropped
    if (!with) throw InputError(name + ": `with` is missing; give the replacing text (\"\" drops the lines)");
    m.with = *with;
    if (!ids.insert(m.id).second) throw InputError(name + ": the id is used twice; give each mutant its own");
    if (m.with == m.replace) throw InputError(name + ": `with` equals `replace`; a mutant must change the shader");
    const fs::path file = shaders / m.file;
    if (!fs::is_regular_file(file)) throw InputError(name + ": no shader " + file.string() + "; name a file under shaders/");
    const size_t n = occurrences(readText(file), m.replace);
    if (n != 1)
      throw InputError(name + ": its `replace` text occurs " + std::to_string(n) + " times in " + m.file +
                       "; it must occur exactly once (update the mutant to the shader as it is)");
    f.mutants.push_back(m);
  }
  if (f.mutants.size() < kMinMutants)
    throw InputError(path.string() + ": " + std::to_string(f.mutants.size()) + " mutants; a step needs at least " +
                     std::to_string(kMinMutants));
  return f;
}

struct Run {
  Finished finished;
  size_t tests = 0;                  // tests the binary ran
  std::vector<std::string> failed;   // full names of the tests that failed
  std::vector<std::string> skipped;
};

// The render tests against the shader tree `shaders`, their report read back from gtest's JSON. `limitS`
// bounds a run that never ends (a mutant can loop forever in a shader): it is killed then.
Run runTests(const std::string& binary, const std::string& filter, const fs::path& shaders, const fs::path& scratch,
             double limitS) {
  fs::create_directories(scratch);
  const fs::path report = scratch / "report.json";
  Run r;
  r.finished = runProcess({.argv = {binary, "--gtest_filter=" + filter, "--gtest_output=json:" + report.string()},
                           .env = {"CGLAB_SHADER_DIR=" + shaders.string(), "CGLAB_TEST_TMP=" + (scratch / "tmp").string(),
                                   "CGLAB_GL_DEBUG=1", "CGLAB_LANG=en"},
                           .stdoutFile = (scratch / "stdout.log").string(),
                           .stderrFile = (scratch / "stderr.log").string(),
                           .dieWithParent = true},
                          limitS);
  if (!fs::exists(report)) return r;  // killed or crashed before gtest wrote it
  const nlohmann::json j = nlohmann::json::parse(readText(report), nullptr, false);
  if (j.is_discarded()) return r;
  for (const auto& suite : j.value("testsuites", nlohmann::json::array()))
    for (const auto& test : suite.value("testsuite", nlohmann::json::array())) {
      const std::string name = suite.value("name", "") + "." + test.value("name", "");
      ++r.tests;
      if (test.contains("failures")) r.failed.push_back(name);
      if (test.value("result", "") == "SKIPPED") r.skipped.push_back(name);
    }
  return r;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// What ended a run that has no test failures in its report.
std::string ending(const Finished& f) {
  switch (f.ending) {
    case Finished::TimedOut: return "the test binary ran past its time limit (" + std::to_string(int(f.seconds)) + " s)";
    case Finished::Signalled: return "the test binary died of signal " + std::to_string(f.code);
    case Finished::NotStarted: return "the test binary did not start";
    case Finished::Exited: return "the test binary exited with status " + std::to_string(f.code);
  }
  return "";
}

void copyTree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive);
}

int check(const std::string& binary, const fs::path& mutantsPath) {
  const fs::path source = fs::path(CGLAB_SOURCE_DIR) / "shaders";
  const MutantsFile f = load(mutantsPath, source);
  const fs::path work = makeTempDir("cglab-mutants-" + f.step);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() { std::error_code ec; fs::remove_all(dir, ec); }
  } cleanup{work};

  copyTree(source, work / "unmutated" / "shaders");
  const Run base = runTests(binary, f.tests, work / "unmutated" / "shaders", work / "unmutated", 0);
  std::printf("%s: %zu tests (%s) on the unmutated shaders, %.1f s\n", f.step.c_str(), base.tests, f.tests.c_str(),
              base.finished.seconds);
  if (!base.finished.succeeded() || base.tests == 0 || !base.skipped.empty()) {
    std::fprintf(stderr, "mutation check %s: the step's tests must all pass, unskipped, on the unmutated shaders "
                 "before a mutant can be judged; %s%s%s\n", f.step.c_str(),
                 base.tests == 0 ? "the filter selects no test" : ending(base.finished).c_str(),
                 base.failed.empty() ? "" : "; failed: ", joined(base.failed).c_str());
    return 1;
  }
  // a mutant that makes a test loop forever is caught by that: killed at 3x the untouched run, plus a minute
  const double limitS = 3 * base.finished.seconds + 60;

  std::vector<std::string> survivors;
  for (const Mutant& m : f.mutants) {
    const fs::path dir = work / m.id, shaders = dir / "shaders";
    copyTree(source, shaders);
    std::string src = readText(shaders / m.file);
    src.replace(src.find(m.replace), m.replace.size(), m.with);
    std::ofstream(shaders / m.file, std::ios::binary | std::ios::trunc) << src;
    const Run r = runTests(binary, f.tests, shaders, dir, limitS);
    if (r.finished.ending == Finished::NotStarted)  // no test ran: that says nothing of the mutant
      throw std::runtime_error("the test binary " + binary + " did not start for mutant " + m.id);
    std::string by = joined(r.failed);
    if (by.empty() && !r.finished.succeeded()) by = ending(r.finished);
    if (by.empty()) survivors.push_back(m.id);
    std::printf("%s %-28s %s (%.1f s)  [%s]\n", f.step.c_str(), m.id.c_str(),
                by.empty() ? "SURVIVED every test" : ("killed by " + by).c_str(), r.finished.seconds, m.why.c_str());
    std::fflush(stdout);
    fs::remove_all(dir);
  }
  if (!survivors.empty()) {
    std::fprintf(stderr, "mutation check %s: %zu of %zu mutants passed every test: %s; add a test that fails on each "
                 "(%s)\n", f.step.c_str(), survivors.size(), f.mutants.size(), joined(survivors).c_str(),
                 mutantsPath.string().c_str());
    return 1;
  }
  std::printf("%s: all %zu mutants killed\n", f.step.c_str(), f.mutants.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: mutation_check RENDER_TESTS MUTANTS.toml\n");
    return 2;
  }
  try {
    return check(argv[1], argv[2]);
  } catch (const InputError& e) {
    std::fprintf(stderr, "mutation check: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mutation check: internal error: %s\n", e.what());
    return 1;
  }
}
