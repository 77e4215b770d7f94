#include "common/grade/calibration.h"

#include <filesystem>

#include "common/i18n/text.h"
#include "common/os/temp_dir.h"

namespace cglab::grade {

namespace fs = std::filesystem;

std::vector<CheckRow> checkAssignment(Grader& grader) {
  const Assignment& a = grader.assignment();
  std::vector<CheckRow> rows;
  auto full = [](const GradeResult& r) { return !r.internalError && r.score >= r.maxScore; };
  const fs::path tmp = makeTempDir("cglab-check");
  writeSolution(a, tmp / "solution");
  writeKit(a, tmp / "kit");
  CheckRow sol{"solution", "(reference)", grader.grade(tmp / "solution"), false, ""};
  sol.ok = full(sol.result), sol.verdict = sol.ok ? "full marks" : "must score full marks";
  rows.push_back(sol);
  // the starter kit as handed out: it must compile (students run it first) and must not pass
  CheckRow kit{"starter", "(kit)", grader.grade(tmp / "kit"), false, ""};
  // the summary's line, in the report's language (tr: the grader wrote it so)
  const bool compiles =
      kit.result.output.find(tr("Your shader does not compile, so every test it runs in scores 0:")) == std::string::npos;
  kit.ok = compiles && !kit.result.internalError && kit.result.score < kit.result.maxScore;
  kit.verdict = kit.ok ? "compiles, not full marks" : compiles ? "must not score full marks" : "must compile";
  rows.push_back(kit);
  size_t mutants = 0;
  for (bool mutant : {false, true})  // the rewrites first, then the mutants
    for (const Variant& v : a.variants) {
      if (v.mutant != mutant) continue;
      writeVariant(a, v, tmp / ("variant-" + v.id));
      CheckRow row{mutant ? "mutant" : "equivalent", v.id, grader.grade(tmp / ("variant-" + v.id)), false, ""};
      if (mutant) {
        ++mutants;
        for (const auto& t : row.result.tests)
          if (t.score < t.maxScore / 2) row.verdict += (row.verdict.empty() ? "below half on " : ", ") + t.id;
        row.ok = !row.verdict.empty() && !row.result.internalError;
        if (!row.ok) row.verdict = "must score below half on at least one test";
      } else {
        row.ok = full(row.result), row.verdict = row.ok ? "full marks" : "must score full marks";
      }
      rows.push_back(row);
    }
  fs::remove_all(tmp);
  if (mutants < 3)
    rows.push_back({"mutant", "(count)", {}, false, std::to_string(mutants) + " mutants; an assignment needs at least 3"});
  return rows;
}

}  // namespace cglab::grade
