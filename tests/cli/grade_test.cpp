// Automated grading (docs/grading.md): every assignment calibrated against its solution, rewrites and mutants;
// a compile error, an endless loop and bad submissions each end in a valid results.json; a class folder is
// graded one submission per process. Renders are 128x96, a child process of the cglab binary each.
//
// `grade` runs as the command (`CGLAB_BINARY grade ...`, a child process), so its exit status, its options and
// the binary its renders use are those a user gets; the calibration uses a Grader in-process.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <toml++/toml.h>

#include "common/gl/program.h"
#include "common/grade/calibration.h"
#include "common/grade/grade_cmd.h"
#include "common/image/image_io.h"
#include "common/params/params.h"
#include "tests/tiers.h"

using namespace cglab;
using namespace cglab::grade;
namespace fs = std::filesystem;

namespace {

fs::path testDir() {
  const fs::path d = fs::path(CGLAB_TEST_TMP) / "grade" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A calibration variant of assignments/<assignment>/variants.toml written out as a submission folder `dir`.
fs::path variant(const std::string& assignment, const std::string& id, const fs::path& dir) {
  const Assignment a = loadAssignment(assignment);
  writeVariant(a, findVariant(a, id), dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `cglab grade ARGS` run as the command it is (a child process of the built binary): its exit status.
// `env`: assignments put in front (VAR=value ...).
int gradeCmd(const std::vector<std::string>& args, const std::string& env = "") {
  std::string cmd = env + " '" CGLAB_BINARY "' grade";
  for (const auto& a : args) {
    std::string quoted;
    for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    cmd += " '" + quoted + "'";
  }
  const fs::path log = fs::path(CGLAB_TEST_TMP) / "grade" / "last-grade.log";
  fs::create_directories(log.parent_path());
  const int rc = std::system((cmd + " > '" + log.string() + "." + std::to_string(getpid()) + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// A submission: the reference procedural_bump.frag with `from` replaced by `to` (which must occur).
fs::path bumpSubmission(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string src = slurp(fs::path(CGLAB_SOURCE_DIR) / "shaders/10_surface_detail/procedural_bump.frag");
  const size_t at = src.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) src.replace(at, from.size(), to);
  fs::create_directories(dir);
  std::ofstream(dir / "procedural_bump.frag") << src;
  return dir;
}

// Gradescope's results format, and what this grader adds: every test with its fields, scores that add up.
nlohmann::json readResults(const fs::path& path) {
  const auto j = nlohmann::json::parse(slurp(path));
  for (const char* k : {"score", "execution_time", "output", "tests"}) EXPECT_TRUE(j.contains(k)) << k;
  double sum = 0;
  for (const auto& t : j["tests"]) {
    for (const char* k : {"name", "score", "max_score", "status", "output", "visibility"}) EXPECT_TRUE(t.contains(k)) << k;
    EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed");
    EXPECT_EQ(t["status"] == "passed", t["score"].get<double>() >= t["max_score"].get<double>());
    sum += t["score"].get<double>();
  }
  EXPECT_NEAR(j["score"].get<double>(), sum, 1e-6);
  return j;
}

std::string lineOf(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    if (l.find(needle) != std::string::npos) return std::to_string(n);
  }
  return "?";
}

}  // namespace

TEST(Grade, EveryAssignmentIsFound) {
  const auto ids = assignmentIds();  // the four: steps 10.1, 10.2, 10.3, 10.5
  for (const char* id : {"bump", "normal_map", "moon", "displacement"})
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
  EXPECT_THROW(loadAssignment("no_such_assignment"), InputError);
}

// variants.toml names only regions the assignment has, each variant once, each replacing something.
TEST(Grade, ABadVariantIsRefusedNamingItsLine) {
  const fs::path dir = testDir();
  fs::copy(fs::path(CGLAB_SOURCE_DIR) / "assignments/bump", dir / "bump", fs::copy_options::recursive);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[[mutant]]\nid = \"x\"\n[mutant.regions]\nnope = \"N = vec3(0.0);\\n\"\n", "TODO(nope)"},
      {"[[mutant]]\nid = \"x\"\n", "replaces no region"},
      {"[[mutant]]\nid = \"x\"\n[mutant.regions]\nbump = 3\n", "must be a string"},
      {"[[mutant]]\nid = \"x\"\n[mutant.regions]\nbump = \"\"\n[[equivalent]]\nid = \"x\"\n[equivalent.regions]\nbump = \"\"\n",
       "a second variant"}};
  for (const auto& [text, expected] : bad) {
    std::ofstream(dir / "bump/variants.toml") << text;
    try {
      loadAssignment((dir / "bump").string());
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("variants.toml:"), std::string::npos) << e.what();
    }
  }
}

// Without renders: the assignment loads, its kit differs from our shaders only inside the TODO regions, and
// so does every mutant and rewrite (a change to the shaders outside the regions must be carried over to them).
class AssignmentFiles : public ::testing::TestWithParam<std::string> {};

TEST_P(AssignmentFiles, KitMutantsAndRewritesChangeOnlyTheTodoRegions) {
  const fs::path dir = testDir();
  // an assignment that does not load (its TODO markers missing from a shader, say) fails here with the
  // loader's message, which names the file and the markers: never a skip
  const Assignment a = loadAssignment(GetParam());
  EXPECT_EQ(a.maxScore(), 100);
  writeKit(a, dir / "kit");
  for (const char* script : {"run", "grade"})
    EXPECT_NE(fs::status(dir / "kit" / script).permissions() & fs::perms::owner_exec, fs::perms::none) << script;
  // README.md in the course's language (Chinese), the English beside it, each with its grading section
  EXPECT_EQ(a.language, "zh");
  EXPECT_NE(slurp(dir / "kit/README.md").find("\n## 评分方式\n"), std::string::npos);
  EXPECT_NE(slurp(dir / "kit/README.md").find("## 你的任务"), std::string::npos);
  EXPECT_NE(slurp(dir / "kit/README.en.md").find("\n## How it is graded\n"), std::string::npos);
  EXPECT_EQ(slurp(dir / "kit/README.md").find("How it is graded"), std::string::npos);
  // a script that finds no cglab says so in the locale's language, or the course's where there is none
  for (const auto& [env, words] : {std::pair<std::string, std::string>{"CGLAB_LANG=zh", "找不到 cglab"},
                                   {"LANG=en_US.UTF-8", "cglab not found"}, {"", "找不到 cglab"}}) {
    const std::string err = (dir / "script.err").string();
    const int rc = std::system(("env -u CGLAB_LANG -u LC_ALL -u LC_MESSAGES -u LANG CGLAB=/nonexistent/cglab " + env + " sh " +
                                (dir / "kit/run").string() + " 2> " + err).c_str());
    EXPECT_EQ(WEXITSTATUS(rc), 2) << env;
    EXPECT_NE(slurp(err).find(words), std::string::npos) << env << ": " << slurp(err);
  }
  std::vector<fs::path> folders = {dir / "kit"};  // the student's files keep their paths under shaders/
  size_t mutants = 0;
  for (const Variant& v : a.variants) {
    writeVariant(a, v, dir / v.id);
    folders.push_back(dir / v.id);
    mutants += v.mutant;
  }
  EXPECT_GE(mutants, 3u);
  EXPECT_GT(a.variants.size(), mutants) << "no rewrite that must score full marks";
  for (const auto& folder : folders) {
    SCOPED_TRACE(folder.string());
    bool changed = false;
    for (const auto& f : a.files) {
      const fs::path ref = gl::shaderRoot() / f;
      const fs::path copy = folder / "shaders" / f;
      ASSERT_TRUE(fs::exists(copy));
      const TodoSplit reference = splitTodos(slurp(ref), ref.string()), s = splitTodos(slurp(copy), copy.string());
      EXPECT_EQ(s.outside, reference.outside) << copy;
      changed = changed || s.regions != reference.regions;
    }
    EXPECT_TRUE(changed) << "the same as the reference";
  }
}

INSTANTIATE_TEST_SUITE_P(Assignments, AssignmentFiles, ::testing::ValuesIn(assignmentIds()),
                         [](const auto& info) { return info.param; });

// The calibration of the issue: the reference and an algebraically equivalent rewrite score full marks,
// every mutant below half on at least one test, and the starter kit compiles without passing.
class Calibration : public ::testing::TestWithParam<std::string> {};

TEST_P(Calibration, SolutionAndRewritesFullMutantsBelowHalf) {
  const Assignment a = loadAssignment(GetParam());  // throws (fails) with the loader's message
  Grader grader(a);
  const auto rows = checkAssignment(grader);
  size_t mutants = 0, equivalents = 0;
  for (const auto& row : rows) {
    std::string scores;
    for (const auto& t : row.result.tests) scores += t.id + "=" + std::to_string(t.score) + " ";
    EXPECT_TRUE(row.ok) << row.kind << " " << row.name << ": " << row.verdict << "; " << scores << "\n" << row.result.output;
    mutants += row.kind == "mutant", equivalents += row.kind == "equivalent";
  }
  EXPECT_GE(mutants, 3u);
  EXPECT_GE(equivalents, 1u);
}

INSTANTIATE_TEST_SUITE_P(Assignments, Calibration, ::testing::ValuesIn(assignmentIds()),
                         [](const auto& info) { return info.param; });

TEST(Grade, CompileErrorScoresZeroQuotingTheStudentsFileAndLine) {
  const fs::path dir = testDir();
  const fs::path sub = bumpSubmission(dir / "sub", "N = safeNormalize(N, geoN);", "N = safeNormalize(N, geoN)");
  ASSERT_EQ(gradeCmd({"bump", sub.string(), "-o", (dir / "out/results.json").string()}), 0);
  const auto j = readResults(dir / "out/results.json");
  EXPECT_EQ(j["score"], 0.0);
  // Mesa notices the missing ; at the next statement, the line after the comment that follows
  const std::string src = slurp(sub / "procedural_bump.frag");
  const std::string at = "procedural_bump.frag:" + lineOf(src, "vec3 L = safeNormalize");
  const std::string summary = j["output"];
  EXPECT_NE(summary.find("does not compile"), std::string::npos) << summary;
  EXPECT_NE(summary.find(at + ": error: syntax error"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("cglab-grade-"), std::string::npos) << "the grader's work folder is no business of the student's";
  for (const auto& t : j["tests"]) {
    EXPECT_EQ(t["score"], 0.0);
    EXPECT_NE(t["output"].get<std::string>().find(at), std::string::npos) << t["output"];
  }
}

// A bump shader that loops wherever `condition` holds, for a long time. llvmpipe ends every loop after 65535
// iterations, all the loops of one shader invocation together (LP_MAX_TGSI_LOOP_ITERATIONS in Mesa's gallivm),
// so a loop that never exits is, there, a slow shader: with a one-sine body a 128x96 torus took 2.0 s here and
// ended within the 3 s limit on the CI machine. This body is 32 dependent sines: 16 sines took 19 s here, so
// a machine 5x faster is still far over the limit, while the sets that never enter the loop render in 0.8 s
// (compiling it included). The exit depends on a window coordinate, which no compiler knows is never
// negative: no loop analysis gives it a trip count.
fs::path endlessLoopSubmission(const fs::path& dir, const std::string& condition) {
  return bumpSubmission(dir, "N = safeNormalize(N, geoN);",
                        "#define S4 N = N + 1e-30 * sin(t * N); N = N + 1e-30 * sin(t * N); "
                        "N = N + 1e-30 * sin(t * N); N = N + 1e-30 * sin(t * N);\n"
                        "    for (float t = 0.0; " + condition + " && gl_FragCoord.x >= 0.0; t += 1.0) "
                        "{ S4 S4 S4 S4 S4 S4 S4 S4 }\n"
                        "    N = safeNormalize(N, geoN);");
}

// The loop runs only where a < 0, which one set of one test has: that set scores 0, the rest are graded.
TEST(Grade, EndlessLoopCostsItsTestNotTheGrader) {
  const fs::path dir = testDir();
  const fs::path sub = endlessLoopSubmission(dir / "sub", "a < 0.0");
  ASSERT_EQ(gradeCmd({"bump", sub.string(), "-o", (dir / "results.json").string(), "--time-limit", "3"}), 0);
  const auto j = readResults(dir / "results.json");
  for (const auto& t : j["tests"]) {
    const std::string out = t["output"];
    if (t["extra_data"]["id"] == "sphere") {  // its second set has a = -0.45
      EXPECT_NEAR(t["score"].get<double>(), t["max_score"].get<double>() / 2, 1e-9);
      const std::string stopped = "did not finish within ";
      const size_t at = out.find(stopped);
      ASSERT_NE(at, std::string::npos) << out;
      EXPECT_NE(out.find("(an endless loop?)"), std::string::npos) << out;
      // the loop cost its limit (3 s, or 5x the reference's time on a busy machine) and the kill, not more
      const double limit = std::stod(out.substr(at + stopped.size()));
      EXPECT_LT(t["extra_data"]["sets"][1]["seconds_submission"].get<double>(), limit + 1.5) << out;
    } else {
      EXPECT_EQ(t["status"], "passed") << out;
    }
  }
}

TEST(Grade, MutantGetsAReportWithDiffImagesAndActionableLines) {
  const fs::path dir = testDir();
  const fs::path mutant = variant("normal_map", "normalize_forgotten", dir / "submission");
  ASSERT_EQ(gradeCmd({"normal_map", mutant.string(), "-o", (dir / "alice.json").string()}), 0);
  const auto j = readResults(dir / "alice.json");
  EXPECT_LT(j["score"].get<double>(), 50);
  const std::string report = slurp(dir / "alice.report.txt");
  EXPECT_NE(report.find("normalize N"), std::string::npos) << report;
  for (const auto& t : j["tests"]) {
    if (t["status"] == "passed") continue;
    const std::string image = t["extra_data"]["diff_image"];
    EXPECT_EQ(image, (dir / ("alice." + t["extra_data"]["id"].get<std::string>() + ".diff.png")).string());
    EXPECT_NE(report.find(fs::path(image).filename().string()), std::string::npos);
    const Image diff = readImage(image);
    EXPECT_EQ(diff.width, 3 * 2 * 128);  // reference | submission | difference, twice the render's size
  }
}

// Every assignment graded on GL 4.1 core and on OpenGL ES 3.0 (tests/tiers.h), as a student's Mac or browser
// would draw it: the grader's renders are children that draw on the tier asked for (CGLAB_GL). On each, the
// reference solution takes full marks and the assignment's first mutant of variants.toml loses some: the
// references are drawn on the same tier, so the grading means the same.
TEST(Grade, EveryAssignmentGradesAlikeOnEachGlTier) {
  const fs::path dir = testDir();
  for (const std::string tier : {"4.1", "es3.0"}) {
    const std::string env = test::tierEnvironment().at(tier) + " CGLAB_GL=" + tier;
    for (const std::string& id : assignmentIds()) {
      SCOPED_TRACE(tier + " " + id);
      const Assignment a = loadAssignment(id);
      const auto mutant = std::find_if(a.variants.begin(), a.variants.end(), [](const Variant& v) { return v.mutant; });
      ASSERT_NE(mutant, a.variants.end()) << "the assignment has no mutant to grade";
      const fs::path solution = dir / tier / id / "solution", wrong = dir / tier / id / mutant->id;
      writeSolution(a, solution);
      writeVariant(a, *mutant, wrong);
      ASSERT_EQ(gradeCmd({id, solution.string(), "-o", (solution.string() + ".json")}, env), 0);
      ASSERT_EQ(gradeCmd({id, wrong.string(), "-o", (wrong.string() + ".json")}, env), 0);
      EXPECT_DOUBLE_EQ(readResults(solution.string() + ".json")["score"].get<double>(), a.maxScore());
      EXPECT_LT(readResults(wrong.string() + ".json")["score"].get<double>(), a.maxScore()) << mutant->id;
    }
  }
}

TEST(Grade, BadSubmissionsStillWriteResults) {
  const fs::path dir = testDir();
  fs::create_directories(dir / "empty");
  ASSERT_EQ(gradeCmd({"bump", (dir / "empty").string(), "-o", (dir / "empty.json").string()}), 0);
  auto j = readResults(dir / "empty.json");
  EXPECT_EQ(j["score"], 0.0);
  EXPECT_NE(j["output"].get<std::string>().find("procedural_bump.frag is missing"), std::string::npos) << j["output"];

  const fs::path sneaky = bumpSubmission(dir / "sneaky", "#include \"common/ads.glsl\"", "#include \"../../../etc/passwd\"");
  ASSERT_EQ(gradeCmd({"bump", sneaky.string(), "-o", (dir / "sneaky.json").string()}), 0);
  j = readResults(dir / "sneaky.json");
  EXPECT_EQ(j["score"], 0.0);
  EXPECT_NE(j["output"].get<std::string>().find("leaves the shader folder"), std::string::npos) << j["output"];

  EXPECT_EQ(gradeCmd({"no_such_assignment", (dir / "empty").string(), "-o", (dir / "unknown.json").string()}), 2);
  j = readResults(dir / "unknown.json");
  EXPECT_NE(j["output"].get<std::string>().find("unknown assignment 'no_such_assignment'"), std::string::npos);
  EXPECT_EQ(gradeCmd({"bump", (dir / "nowhere").string(), "-o", (dir / "nowhere.json").string()}), 2);
  EXPECT_NE(readResults(dir / "nowhere.json")["output"].get<std::string>().find("does not exist"), std::string::npos);
  EXPECT_EQ(gradeCmd({"bump", (dir / "empty").string()}), 2);  // no -o: nowhere to write
}

// One process per submission, all at once, each with its own results: nothing shared but the binary.
TEST(Grade, ClassFolderOneSubmissionPerProcess) {
  const fs::path dir = testDir();
  variant("bump", "vector_cosine", dir / "class/alice");
  variant("bump", "cosine", dir / "class/bob");
  bumpSubmission(dir / "class/carol", "vec3 N;", "vec3 N");
  std::vector<pid_t> children;
  for (const char* student : {"alice", "bob", "carol"}) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
      _exit(gradeCmd({"bump", (dir / "class" / student).string(), "-o", (dir / "results" / student / "results.json").string()}));
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = -1;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(readResults(dir / "results/alice/results.json")["score"], 100.0);
  EXPECT_LT(readResults(dir / "results/bob/results.json")["score"].get<double>(), 50);
  EXPECT_EQ(readResults(dir / "results/carol/results.json")["score"], 0.0);
}

TEST(Grade, AssignmentCommandWritesKitAndSolution) {
  const fs::path dir = testDir();
  EXPECT_EQ(runAssignmentCmd({"make", "normal_map", "-o", (dir / "kit").string()}), 0);
  EXPECT_TRUE(fs::exists(dir / "kit/shaders/10_surface_detail/calc_new_normal.glsl"));
  EXPECT_TRUE(fs::exists(dir / "kit/shaders/common/safe.glsl"));                // what the step includes
  EXPECT_FALSE(fs::exists(dir / "kit/shaders/10_surface_detail/procedural_bump.frag"));  // and nothing else
  const std::string starter = slurp(dir / "kit/shaders/10_surface_detail/calc_new_normal.glsl");
  EXPECT_EQ(starter.find("retrievedNormal * 2.0 - 1.0"), std::string::npos) << "the kit gives the answer away";
  EXPECT_NE(starter.find("// TODO(normal) begin"), std::string::npos);
  EXPECT_EQ(runAssignmentCmd({"solution", "normal_map", "-o", (dir / "solution").string()}), 0);
  EXPECT_EQ(slurp(dir / "solution/shaders/10_surface_detail/calc_new_normal.glsl"),
            slurp(gl::shaderRoot() / "10_surface_detail/calc_new_normal.glsl"));
  EXPECT_THROW(runAssignmentCmd({"make", "normal_map", "-o", (dir / "kit").string()}), InputError);  // never overwrites
}

// Option errors are bad input like any other: exit 2, and results.json says so (docs/grading.md promises a
// results.json in every case where -o is given).
TEST(Grade, OptionErrorsStillWriteResults) {
  const fs::path dir = testDir();
  fs::create_directories(dir / "sub");
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--time-limit", "abc"},
                                              std::vector<std::string>{"--time-limit", "0"},
                                              std::vector<std::string>{"--frobnicate"},
                                              std::vector<std::string>{"extra-positional"}}) {
    SCOPED_TRACE(extra.front());
    fs::remove(dir / "results.json");
    std::vector<std::string> args = {"bump", (dir / "sub").string(), "-o", (dir / "results.json").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(gradeCmd(args), 2);
    ASSERT_TRUE(fs::exists(dir / "results.json"));
    const auto j = readResults(dir / "results.json");
    EXPECT_EQ(j["score"], 0.0);
    EXPECT_NE(j["output"].get<std::string>().find("Not graded: "), std::string::npos) << j["output"];
  }
}

// A write that fails (here: a file-size limit of one 512-byte block, as a full disk would) never leaves a
// truncated results.json: the file is whole JSON or absent, the grader exits 1, and no temporary is left.
TEST(Grade, AFailedWriteLeavesNoTruncatedResults) {
  const fs::path dir = testDir();
  const fs::path sub = bumpSubmission(dir / "sub", "vec3 N;", "vec3 N;");
  const int status = gradeCmd({"bump", sub.string(), "-o", (dir / "out/results.json").string()}, "trap '' XFSZ; ulimit -f 1;");
  EXPECT_EQ(status, 1);
  if (fs::exists(dir / "out/results.json")) {
    EXPECT_NO_THROW(nlohmann::json::parse(slurp(dir / "out/results.json")));
  }
  for (const auto& e : fs::directory_iterator(dir / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// The renders run the binary that grades (a hard link elsewhere here), not the build tree's.
TEST(Grade, RendersUseTheBinaryThatGrades) {
  const fs::path dir = testDir();
  fs::create_directories(dir / "bin");
  std::error_code ec;
  fs::create_hard_link(CGLAB_BINARY, dir / "bin/cglab", ec);
  if (ec) fs::copy_file(CGLAB_BINARY, dir / "bin/cglab");
  const fs::path sub = variant("bump", "vector_cosine", dir / "submission");
  const std::string cmd = (dir / "bin/cglab").string() + " grade bump " + sub.string() + " -o " +
                          (dir / "results.json").string() + " > " + (dir / "log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << slurp(dir / "log");
  const auto j = readResults(dir / "results.json");
  EXPECT_EQ(j["extra_data"]["binary"], (dir / "bin/cglab").string());
  EXPECT_EQ(j["score"], 100.0);
}

// A submission's render never runs beside a reference render: a student's endless loop would slow the
// reference and so stretch the limit scaled from the reference's time.
TEST(Grade, ReferencesNeverRenderBesideASubmission) {
  Grader grader(loadAssignment("bump"));
  const GradeResult r = grader.grade(variant("bump", "cosine", testDir() / "submission"));
  EXPECT_FALSE(r.internalError) << r.output;
  size_t refs = 0, subs = 0;
  for (const auto& a : grader.spans()) {
    refs += a.kind == "reference", subs += a.kind == "submission";
    for (const auto& b : grader.spans())
      if (a.kind == "reference" && b.kind == "submission") {
        EXPECT_TRUE(a.endS <= b.startS || b.endS <= a.startS)
            << "reference " << a.startS << ".." << a.endS << " s beside submission " << b.startS << ".." << b.endS << " s";
      }
  }
  EXPECT_EQ(refs, 6u);  // bump: 3 tests, 6 sets
  EXPECT_EQ(subs, 6u);
}

// A whole submission has a cap: once its renders have used submission_limit_s, the remaining sets are not
// run. Here every render loops forever, the limit per render is 2 s and the submission's 3 s.
TEST(Grade, AWholeSubmissionHasATimeCap) {
  const fs::path dir = testDir();
  fs::copy(fs::path(CGLAB_SOURCE_DIR) / "assignments/bump/assignment.toml", dir / "assignment.toml");
  std::string toml = slurp(dir / "assignment.toml");
  toml.replace(toml.find("time_limit_s = 10"), 17, "time_limit_s = 2\nsubmission_limit_s = 3");
  std::ofstream(dir / "assignment.toml") << toml;
  const fs::path sub = endlessLoopSubmission(dir / "sub", "a > -100.0");
  Grader grader(loadAssignment(dir.string()));
  const GradeResult r = grader.grade(sub);
  double used = 0;
  for (const auto& s : grader.spans())
    if (s.kind == "submission") used += s.endS - s.startS;
  EXPECT_LT(used, 3 + 1.5) << "3 s, plus the last render's kill and the polling";
  EXPECT_NE(reportText(r).find("not run: your renders used the whole submission's 3 s"), std::string::npos) << reportText(r);
  // every render loops forever: the ones that ran were stopped, the rest were not run
  EXPECT_EQ(r.score, 0.0) << reportText(r);
}

// Too many files, or a "shader" too large, are refused before anything is read or rendered.
TEST(Grade, OversizedSubmissionsAreRefused) {
  const fs::path dir = testDir();
  const fs::path big = bumpSubmission(dir / "big", "vec3 N;", "vec3 N;");
  std::ofstream(big / "procedural_bump.frag", std::ios::app) << std::string(300 * 1024, '/') << "\n";
  ASSERT_EQ(gradeCmd({"bump", big.string(), "-o", (dir / "big.json").string()}), 0);
  EXPECT_NE(readResults(dir / "big.json")["output"].get<std::string>().find("a shader is at most 256 KiB"), std::string::npos);
  fs::create_directories(dir / "many");
  for (int k = 0; k <= 1000; ++k) std::ofstream(dir / "many" / ("f" + std::to_string(k)));
  ASSERT_EQ(gradeCmd({"bump", (dir / "many").string(), "-o", (dir / "many.json").string()}), 0);
  EXPECT_NE(readResults(dir / "many.json")["output"].get<std::string>().find("more than 1000 files"), std::string::npos);
}

// scripts/run_autograder writes its own results.json when the grader cannot run: valid JSON whatever the
// message holds (a path with a quote and a backslash here).
TEST(Grade, RunAutograderFallbackIsValidJson) {
  const fs::path dir = testDir();
  fs::create_directories(dir / "ag/submission");
  const std::string missing = (dir / "no\"such\\dir/cglab").string();
  const std::string cmd = "AUTOGRADER='" + (dir / "ag").string() + "' CGLAB='" + missing + "' '" CGLAB_SOURCE_DIR
                          "/scripts/run_autograder' bump > '" + (dir / "log").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(slurp(dir / "ag/results/results.json"))) << slurp(dir / "ag/results/results.json");
  EXPECT_NE(j["output"].get<std::string>().find(missing), std::string::npos) << j["output"];
  EXPECT_EQ(j["score"], 0);
}

namespace {

std::string withoutSpace(const std::string& s) {
  std::string o;
  for (char c : s)
    if (!std::isspace((unsigned char)c)) o += c;
  return o;
}

}  // namespace

// A kit's shaders, the student's and the others alike, show no line of the answers: no line of a TODO
// region verbatim, and none of the expressions that are the answer written another way (the displacement in
// the tessellation stages, the decode in the world-space view, the blend in the moon's header). The kit
// still compiles and renders every variant.
TEST_P(AssignmentFiles, KitShowsNoAnswerOutsideItsRegions) {
  const fs::path dir = testDir();
  const Assignment a = loadAssignment(GetParam());
  writeKit(a, dir / "kit");
  std::vector<std::string> answers;  // whitespace removed
  for (const auto& f : a.files)
    for (const auto& [name, body] : splitTodos(slurp(gl::shaderRoot() / f), f).regions)
      for (const auto& line : body) {
        const std::string code = withoutSpace(line.substr(0, line.find("//")));
        if (code.size() >= 12) answers.push_back(code);  // short lines (`}`, `N = n;`) say nothing
      }
  const std::map<std::string, std::vector<std::string>> rewritten = {
      {"displacement", {"*(height*height_scale)", "*height_scale),1.0)", "vertNormal·h·height_scale"}},
      {"normal_map", {"*2.0-1.0"}},
      {"moon", {"texel*(light.ambient"}},  // code; the hint says it in words, on purpose
      {"bump", {}},
      {"pom", {"st-P*tHit", "perDepth/vz"}}};
  for (const auto& r : rewritten.at(a.id)) answers.push_back(r);
  ASSERT_FALSE(answers.empty());
  for (const auto& e : fs::recursive_directory_iterator(dir / "kit/shaders")) {
    if (!e.is_regular_file()) continue;
    const std::string text = withoutSpace(slurp(e.path()));
    for (const auto& answer : answers) EXPECT_EQ(text.find(answer), std::string::npos) << e.path() << " shows " << answer;
    EXPECT_EQ(text.find("HIDDEN("), std::string::npos) << e.path();
  }
  const std::map<std::string, std::vector<std::string>> variants = {
      {"displacement", {"variant=vertex", "variant=tessellation"}}, {"normal_map", {"space=tangent", "space=world"}},
      {"moon", {"mode=both"}}, {"bump", {"variant=lecture"}},
      {"pom", {"mode=occlusion", "mode=relief", "self_shadow=true", "surface=terrain"}}};
  for (const auto& v : variants.at(a.id)) {
    const std::string cmd = "CGLAB_SHADER_DIR='" + (dir / "kit/shaders").string() + "' '" CGLAB_BINARY "' render " +
                            a.step + " --size 32x24 --set " + v + " -o '" + (dir / "kit-render").string() + "' > '" +
                            (dir / "log").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << v << ": " << slurp(dir / "log");
  }
}

namespace {

// The English of ours a report may hold: the grader's catalogue (common/grade/text.toml) cut at its printf
// specifiers, each piece of two words or more (a single word such as "normals" is also a parameter's name, which
// stays the lecture's in both languages), the verdict words, and the assignment's English test names and hints.
std::vector<std::string> englishOfOurs(const Assignment& a) {
  const toml::table doc = toml::parse_file(CGLAB_SOURCE_DIR "/common/grade/text.toml");
  std::vector<std::string> pieces;
  const std::regex specifier("%[-+ 0-9.]*[a-zA-Z%]");
  for (const auto& [key, value] : *doc["zh"].as_table()) {
    const std::string text(key.str());
    for (std::sregex_token_iterator it(text.begin(), text.end(), specifier, -1), end; it != end; ++it) {
      std::string piece = *it;
      piece.erase(0, piece.find_first_not_of(" (;:"));
      piece.erase(piece.find_last_not_of(" ):;") + 1);
      if (piece.find(' ') != std::string::npos &&
          std::count_if(piece.begin(), piece.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); }) >= 6)
        pieces.push_back(piece);
    }
  }
  for (const char* verdict : {"passed", "FAILED", "lost credit", "full credit", "no credit"}) pieces.push_back(verdict);
  for (const auto& t : a.tests) {
    pieces.push_back(t.name.en);
    if (!t.hint.en.empty()) pieces.push_back(t.hint.en);
  }
  return pieces;
}

}  // namespace

// Graded under LANG=zh_CN.UTF-8, each assignment's solution, every one of its mutants and a copy that does not
// compile get a report, and a results.json for Gradescope, with no English sentence of ours from the first line
// to the last; with no locale at all (Gradescope's), the assignment's `language = "zh"` gives the same.
TEST(Grade, ReportsReadInChineseFromTheFirstLineToTheLast) {
  const fs::path dir = testDir();
  for (const std::string& id : assignmentIds()) {
    SCOPED_TRACE(id);
    const Assignment a = loadAssignment(id);
    EXPECT_TRUE(a.missingChinese.empty()) << ::testing::PrintToString(a.missingChinese);
    const auto english = englishOfOurs(a);
    const fs::path solution = dir / id / "solution", broken = dir / id / "broken";
    writeSolution(a, solution);
    writeSolution(a, broken);
    std::ofstream(broken / "shaders" / a.files[0], std::ios::app) << "\nthis line is no GLSL\n";
    std::vector<std::pair<std::string, std::string>> graded = {{"solution", "LANG=zh_CN.UTF-8"}, {"broken", "LANG=zh_CN.UTF-8"}};
    for (const Variant& v : a.variants)
      if (v.mutant) writeVariant(a, v, dir / id / v.id), graded.push_back({v.id, "LANG=zh_CN.UTF-8"});
    ASSERT_GT(graded.size(), 2u) << "no mutant";
    graded.push_back({graded[2].first, ""});  // a mutant with no locale at all
    for (const auto& [name, env] : graded) {
      SCOPED_TRACE(name + (env.empty() ? " (no locale)" : ""));
      const fs::path out = dir / id / (name + (env.empty() ? "-nolocale" : "") + ".json");
      ASSERT_EQ(gradeCmd({id, (dir / id / name).string(), "-o", out.string()},
                         "env -u CGLAB_LANG -u LC_ALL -u LC_MESSAGES -u LANG -u LANGUAGE " + env), 0);
      const auto j = readResults(out);
      std::string everything = slurp(out.string().substr(0, out.string().size() - 5) + ".report.txt") + j["output"].get<std::string>();
      for (const auto& t : j["tests"]) everything += t["name"].get<std::string>() + "\n" + t["output"].get<std::string>();
      EXPECT_NE(everything.find("分"), std::string::npos) << "no Chinese at all:\n" << everything;
      for (const auto& piece : english) EXPECT_EQ(everything.find(piece), std::string::npos) << "'" << piece << "' in:\n" << everything;
    }
  }
}

// `cglab assignment check` refuses an assignment whose tests lack their Chinese name or hint, whose TODO lacks
// its Chinese hint, or whose kit lacks its Chinese README.
TEST(Grade, AssignmentCheckRefusesAnAssignmentWithoutItsChinese) {
  const fs::path dir = testDir();
  fs::copy(fs::path(CGLAB_SOURCE_DIR) / "assignments/bump", dir / "bump");
  std::string toml = slurp(dir / "bump/assignment.toml");
  const std::regex todoHint("\nhint_zh = \"\"\"[^\"]*\"\"\""), testHint("\nhint_zh = \"[^\"\n][^\n]*");
  ASSERT_TRUE(std::regex_search(toml, todoHint)) << "the TODO's hint_zh, a multi-line string, is not where the test looks";
  toml = std::regex_replace(std::regex_replace(toml, todoHint, ""), testHint, "", std::regex_constants::format_first_only);
  std::ofstream(dir / "bump/assignment.toml") << toml;
  fs::remove(dir / "bump/README.zh.md");
  const std::vector<std::string> missing = {"TODO(bump): hint_zh", "torus: hint_zh", "README.zh.md"};
  EXPECT_EQ(loadAssignment((dir / "bump").string()).missingChinese, missing);
  const std::string cmd = "'" CGLAB_BINARY "' assignment check '" + (dir / "bump").string() + "' 2> '" + (dir / "err").string() + "'";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 2);
  for (const auto& m : missing) EXPECT_NE(slurp(dir / "err").find(m), std::string::npos) << slurp(dir / "err");
}
