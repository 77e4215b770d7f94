// `cglab grade` and `cglab assignment` (docs/grading.md).
#pragma once

#include <string>
#include <vector>

namespace cglab::grade {

// Command-line entry points: the arguments after `grade` / `assignment`. Exit status 0 done (whatever the
// score), 2 bad input, 1 internal failure; `grade` writes results.json in every case where -o is given.
int runGradeCmd(const std::vector<std::string>& args);
int runAssignmentCmd(const std::vector<std::string>& args);

}  // namespace cglab::grade
