// `cglab bench grade`: seconds to grade one submission per assignment, as `cglab grade` does it: a fresh
// grader each time, so the reference renders are part of the cost. Goal (the issue): under 30 s here.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/grade/grader.h"
#include "common/bench/bench.h"
#include "common/i18n/text.h"
#include "common/params/params.h"
#include "common/os/process.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using namespace bench;

struct Graded {
  double seconds = 0, renderS = 0;  // the grade, and the median render (reference and submission alike)
  double score = 0;
  int renders = 0;
};

Graded gradeOnce(const grade::Assignment& a, const fs::path& submission) {
  grade::Grader grader(a);
  const auto t0 = Clock::now();
  const grade::GradeResult r = grader.grade(submission);
  Graded g{msSince(t0) / 1000, 0, r.score, grader.renders()};
  std::vector<double> renders;
  for (const auto& t : r.tests)
    for (const auto& s : t.sets)
      for (const char* k : {"seconds_reference", "seconds_submission"})
        if (s.metrics.contains(k)) renders.push_back(s.metrics[k].get<double>());
  if (!renders.empty()) g.renderS = quantile(renders, 0.5);
  return g;
}

void benchGrade(double) {
  const fs::path tmp = fs::temp_directory_path() / ("cglab-bench-grade-" + std::to_string(processId()));
  fs::remove_all(tmp);
  std::printf("\n== grade: seconds to grade one submission, each by a fresh grader (reference renders included; "
              "reference and submission rendered side by side) ==\n");
  std::printf("%-12s %-5s %5s %5s %7s | %-24s %8s %7s %8s %8s | %s\n", "assignment", "step", "tests", "sets", "limit",
              "submission", "score", "renders", "median", "grade s", "goal < 30 s");
  for (const auto& id : grade::assignmentIds()) {
    grade::Assignment a;
    try {
      a = grade::loadAssignment(id);
    } catch (const InputError& e) {
      std::printf("%-12s %s\n", id.c_str(), trf("cannot be loaded: %s", e.what()).c_str());
      continue;
    }
    size_t sets = 0;
    for (const auto& t : a.tests) sets += t.sets.size();
    grade::writeSolution(a, tmp / id / "solution");
    // a compile error: the solution with a line that is no GLSL at the end of its first file
    grade::writeSolution(a, tmp / id / "broken");
    std::ofstream(tmp / id / "broken/shaders" / a.files.front(), std::ios::app) << "\nthis is not GLSL\n";
    std::vector<std::pair<std::string, fs::path>> subs = {{"solution", tmp / id / "solution"}};
    // the first mutant of variants.toml by id, written out as a submission
    const grade::Variant* mutant = nullptr;
    for (const auto& v : a.variants)
      if (v.mutant && (!mutant || v.id < mutant->id)) mutant = &v;
    if (mutant) {
      grade::writeVariant(a, *mutant, tmp / id / "mutant");
      subs.emplace_back("mutant " + mutant->id, tmp / id / "mutant");
    }
    subs.emplace_back("compile error", tmp / id / "broken");
    for (size_t k = 0; k < subs.size(); ++k) {
      const Graded g = gradeOnce(a, subs[k].second);
      const std::string limit = k ? "" : std::to_string(int(a.timeLimitS)) + " s";
      std::printf("%-12s %-5s %5s %5s %7s | %-24s %8.2f %7d %7.2fs %8.1f | %s\n", k ? "" : id.c_str(),
                  k ? "" : a.step.c_str(), k ? "" : std::to_string(a.tests.size()).c_str(),
                  k ? "" : std::to_string(sets).c_str(), limit.c_str(), subs[k].first.c_str(), g.score, g.renders,
                  g.renderS, g.seconds, g.seconds < 30 ? "met" : "missed");
      std::fflush(stdout);
    }
  }
  fs::remove_all(tmp);
  std::printf("renders: child processes (`cglab render --aov normal`, 128x96); median: seconds of one render, spawn to\n"
              "exit; limit: time_limit_s, a submission render's time limit (or 5x its reference's time, if longer);\n"
              "an endless loop costs it once per test.\n");
}

}  // namespace

CGLAB_BENCH("grade", benchGrade);

}  // namespace cglab
