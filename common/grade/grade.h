// `cglab grade` and `cglab assignment` (docs/grading.md): a submission rendered next to the reference, on
// this machine and at grade time, each render a child process of the cglab binary with a time limit, and
// scored test by test into Gradescope's results.json, a report and diff images.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/grade/assignment.h"

namespace cglab {
class Process;  // common/os/process.h
}

namespace cglab::grade {

struct GradeOptions {
  std::string binary = CGLAB_BUILD_DIR "/cglab";  // renders run `BINARY render ...`; the CLI gives its own
  double timeLimitS = 0;                          // per render (see grade.cpp); 0: the assignment's time_limit_s
};

struct SetResult {
  std::string set;     // the parameter set as the assignment writes it
  double credit = 0;   // share of the test's points this set earns, 0..1
  std::string output;  // what was measured and what it means, for the student
  nlohmann::json metrics = nlohmann::json::object();
};

struct TestResult {
  std::string id, name;
  double score = 0, maxScore = 0, seconds = 0;
  std::string output;     // the sets' lines, the hint, the diff image
  std::string diffImage;  // "" when full credit (or no render to show)
  std::vector<SetResult> sets;
  bool passed() const { return score >= maxScore; }
};

struct GradeResult {
  std::string assignment;
  double score = 0, maxScore = 0, seconds = 0;
  std::string output;  // the summary: score, where it was rendered, what stopped the shader
  std::vector<TestResult> tests;
  bool internalError = false;  // the reference could not be rendered: the course's fault, not the student's
  std::string binary;          // the cglab binary that rendered (extra_data.binary)
};

// Gradescope's results format: score, execution_time, output, tests[] (name, score, max_score, status,
// output, visibility), measured numbers under extra_data.
nlohmann::json gradescopeJson(const GradeResult& r);
std::string reportText(const GradeResult& r);  // the summary, then every test's output


// When a render ran, in seconds since its Grader was made: references and submissions never overlap.
struct RenderSpan {
  std::string kind;  // "reference" or "submission"
  double startS = 0, endS = 0;
};

// Grades submissions of one assignment; the reference renders are made once, on first need, and shared by
// every submission this Grader grades (same machine, same binary, same run).
class Grader {
 public:
  Grader(Assignment a, GradeOptions o = {});
  ~Grader();  // removes its work folder
  Grader(const Grader&) = delete;
  Grader& operator=(const Grader&) = delete;
  // With `results` (results.json), writes a placeholder first, so that a file exists even if the grader
  // itself dies, then results.json, RESULTS.report.txt and RESULTS.<test>.diff.png for tests that lost credit.
  GradeResult grade(const std::filesystem::path& submission, const std::filesystem::path& results = {});
  const Assignment& assignment() const { return a_; }
  int renders() const { return renders_; }  // child processes started so far
  const std::vector<RenderSpan>& spans() const { return spans_; }

 private:
  struct Outcome;
  struct Pending {  // a render started: `cglab render` in a child process
    std::shared_ptr<Process> child;
    std::filesystem::path base;
    std::string kind;
  };
  Pending start(const std::filesystem::path& shaders, const std::vector<std::string>& sets,
                const std::filesystem::path& base, const std::string& kind);
  Outcome finish(const Pending& p, double limitS);  // waits; kills it after limitS
  Assignment a_;
  GradeOptions o_;
  std::filesystem::path work_;
  std::map<std::string, std::shared_ptr<Outcome>> references_;  // by parameter set
  int renders_ = 0, graded_ = 0;
  std::vector<RenderSpan> spans_;
  double since(const std::chrono::steady_clock::time_point& t) const;
  std::chrono::steady_clock::time_point made_ = std::chrono::steady_clock::now();
};

// Calibration (`cglab assignment check`): the reference solution and every rewrite of
// assignments/<id>/variants.toml must score full marks, every mutant there (at least 3) below half the points
// of at least one test, and the starter kit must compile without scoring full marks.
struct CheckRow {
  std::string kind, name;  // solution | starter | equivalent | mutant; the variant's id
  GradeResult result;
  bool ok = false;
  std::string verdict;
};
std::vector<CheckRow> checkAssignment(Grader& grader);

// The running executable (/proc/self/exe): the CLI's renders run the binary that grades, not the build tree's.
std::string selfBinary();

// Command-line entry points: the arguments after `grade` / `assignment`. Exit status 0 done (whatever the
// score), 2 bad input, 1 internal failure; `grade` writes results.json in every case where -o is given.
int runGradeCmd(const std::vector<std::string>& args);
int runAssignmentCmd(const std::vector<std::string>& args);

}  // namespace cglab::grade
