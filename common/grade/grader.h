// The grader (docs/grading.md): a submission rendered next to the reference, on this machine and at grade
// time, each render a child process of the cglab binary with a time limit, and scored test by test.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/grade/assignment.h"
#include "common/grade/report.h"

namespace cglab {
class Process;  // common/os/process.h
}

namespace cglab::grade {

struct GradeOptions {
  std::string binary = CGLAB_BUILD_DIR "/cglab";  // renders run `BINARY render ...`; the CLI gives its own
  double timeLimitS = 0;                          // per render (see grader.cpp); 0: the assignment's time_limit_s
};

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

}  // namespace cglab::grade
