// Calibration (`cglab assignment check`, docs/grading.md): the reference solution and every rewrite of
// assignments/<id>/variants.toml must score full marks, every mutant there (at least 3) below half the points
// of at least one test, and the starter kit must compile without scoring full marks.
#pragma once

#include <string>
#include <vector>

#include "common/grade/grader.h"

namespace cglab::grade {

struct CheckRow {
  std::string kind, name;  // solution | starter | equivalent | mutant; the variant's id
  GradeResult result;
  bool ok = false;
  std::string verdict;
};
std::vector<CheckRow> checkAssignment(Grader& grader);

}  // namespace cglab::grade
