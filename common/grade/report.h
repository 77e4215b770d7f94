// What a grade says, in the student's words and in Gradescope's format (docs/grading.md): the results of a
// grade, what a set measured, and results.json and the report text they are written into.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/grade/assignment.h"
#include "common/grade/compare.h"

namespace cglab::grade {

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

// What a set measured, in words a student can act on; the same numbers for results.json's extra_data.
std::string describe(const Comparison& c, const GradeTest& t);
nlohmann::json metricsJson(const Comparison& c);

// The student's view of a render's message: paths in the work folder become the names they submitted.
struct PathNames {
  std::vector<std::pair<std::string, std::string>> map;  // longest prefix first
  std::string operator()(std::string s) const;
};

// printf into a string (a line of the report)
template <class... T>
std::string format(const char* fmt, T... v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, v...);
  return buf;
}

// Scores and seconds as reported: to the hundredth.
double round2(double x);

}  // namespace cglab::grade
