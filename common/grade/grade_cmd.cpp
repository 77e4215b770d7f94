#include "common/grade/grade_cmd.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "common/grade/calibration.h"
#include "common/os/atomic_file.h"
#include "common/params/params.h"

namespace cglab::grade {

namespace fs = std::filesystem;

namespace {

struct CmdArgs {
  std::vector<std::string> positional;
  std::string out;
  double timeLimitS = 0;
  bool help = false;
};

CmdArgs parse(const std::vector<std::string>& args, const char* cmd) {
  CmdArgs a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    auto value = [&] {
      if (i + 1 >= args.size()) throw InputError(std::string(cmd) + ": " + o + " needs a value; see cglab " + cmd + " --help");
      return args[++i];
    };
    if (o == "-h" || o == "--help") a.help = true;
    else if (o == "-o" || o == "--output") a.out = value();
    else if (o == "--time-limit") {
      const std::string v = value();
      char* end = nullptr;
      a.timeLimitS = std::strtod(v.c_str(), &end);
      if (v.empty() || *end || !(a.timeLimitS > 0 && a.timeLimitS <= 600))
        throw InputError("--time-limit '" + v + "': give seconds per render, 0 < S <= 600, e.g. --time-limit 10");
    } else if (o.size() > 1 && o[0] == '-') throw InputError(std::string(cmd) + ": unknown option '" + o + "'; see cglab " + cmd + " --help");
    else a.positional.push_back(o);
  }
  return a;
}

const char* kGradeUsage =
    "usage: cglab grade ASSIGNMENT SUBMISSION_DIR -o results.json [--time-limit S]\n"
    "  ASSIGNMENT: an id (cglab assignment list) or a folder with assignment.toml. Writes results.json\n"
    "  (Gradescope's format), results.report.txt and results.TEST.diff.png for every test that lost credit.\n";
const char* kAssignmentUsage =
    "usage: cglab assignment list\n"
    "       cglab assignment make ID -o DIR       the student's starter kit\n"
    "       cglab assignment solution ID -o DIR   the reference submission, for staff\n"
    "       cglab assignment variant ID NAME -o DIR   a calibration rewrite or mutant as a submission\n"
    "       cglab assignment check ID [--time-limit S]   the solution, equivalents and mutants graded\n";

// The running executable (/proc/self/exe): the CLI's renders run the binary that grades, not the build tree's.
std::string selfBinary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the running cglab binary (/proc/self/exe): " + ec.message());
  return self.string();
}

}  // namespace

int runGradeCmd(const std::vector<std::string>& args) {
  // -o first, by itself: every later error, a bad option's included, is written into results.json too
  fs::path results;
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "-o" || args[i] == "--output") results = args[i + 1];
  GradeResult failed;  // what results.json says when the grade cannot even start
  try {
    const CmdArgs a = parse(args, "grade");
    if (a.help) return std::printf("%s", kGradeUsage), 0;
    if (a.out.empty()) throw InputError("grade: no output given; add -o results.json");
    failed.assignment = a.positional.empty() ? "" : a.positional[0];
    if (a.positional.size() != 2)
      throw InputError("grade takes an assignment and a submission folder: cglab grade bump submission/ -o results.json");
    if (!fs::is_directory(a.positional[1]))
      throw InputError("submission folder '" + a.positional[1] + "' does not exist; give the folder holding the student's files");
    Grader grader(loadAssignment(a.positional[0]), {.binary = selfBinary(), .timeLimitS = a.timeLimitS});
    const GradeResult r = grader.grade(a.positional[1], results);
    std::printf("%s", reportText(r).c_str());
    std::printf("wrote %s\n", results.c_str());
    return r.internalError ? 1 : 0;
  } catch (const std::exception& e) {
    if (results.empty()) throw;
    const bool input = dynamic_cast<const InputError*>(&e) != nullptr;
    failed.output = std::string(input ? "Not graded: " : "The grader failed (ask course staff): ") + e.what() + "\n";
    failed.internalError = !input;
    fs::create_directories(results.parent_path().empty() ? "." : results.parent_path());
    writeTextAtomically(results, gradescopeJson(failed).dump(2) + "\n");
    throw;
  }
}

int runAssignmentCmd(const std::vector<std::string>& args) {
  const CmdArgs a = parse(args, "assignment");
  if (a.help || a.positional.empty()) return std::printf("%s", kAssignmentUsage), a.help ? 0 : 2;
  const std::string& what = a.positional[0];
  if (what == "list") {
    bool allLoad = true;
    for (const auto& id : assignmentIds()) {
      try {
        const Assignment as = loadAssignment(id);
        std::printf("%-14s %-6s %3zu tests %5.4g points  %s\n", id.c_str(), as.step.c_str(), as.tests.size(),
                    as.maxScore(), as.title.c_str());
      } catch (const InputError& e) {
        allLoad = false;
        std::printf("%-14s cannot be loaded: %s\n", id.c_str(), e.what());
      }
    }
    return allLoad ? 0 : 2;
  }
  if (what == "variant") {
    if (a.positional.size() != 3) throw InputError("assignment variant takes an assignment id and a variant name: cglab assignment variant bump cosine -o DIR");
    if (a.out.empty()) throw InputError("assignment variant: no output folder given; add -o DIR");
    const Assignment as = loadAssignment(a.positional[1]);
    const Variant& v = findVariant(as, a.positional[2]);
    writeVariant(as, v, a.out);
    return std::printf("wrote the %s %s into %s\n", v.mutant ? "mutant" : "rewrite", v.id.c_str(), a.out.c_str()), 0;
  }
  if (a.positional.size() != 2) throw InputError("assignment " + what + " takes one assignment id; see cglab assignment list");
  const Assignment as = loadAssignment(a.positional[1]);
  if (what == "make" || what == "solution") {
    if (a.out.empty()) throw InputError("assignment " + what + ": no output folder given; add -o DIR");
    (what == "make" ? writeKit : writeSolution)(as, a.out);
    return std::printf("wrote %s %s\n", what == "make" ? "the starter kit into" : "the reference submission into", a.out.c_str()), 0;
  }
  if (what != "check") throw InputError("assignment: unknown action '" + what + "'; give list, make, solution, variant or check");
  Grader grader(as, {.binary = selfBinary(), .timeLimitS = a.timeLimitS});
  const auto rows = checkAssignment(grader);
  std::printf("%-11s %-24s %8s", "kind", "submission", "score");
  for (const auto& t : as.tests) std::printf(" %10.10s", t.id.c_str());
  std::printf("  verdict\n");
  bool ok = true;
  for (const auto& row : rows) {
    std::printf("%-11s %-24s %8.2f", row.kind.c_str(), row.name.c_str(), row.result.score);
    for (const auto& t : row.result.tests) std::printf(" %10.2f", t.score);
    std::printf("  %s: %s\n", row.ok ? "ok" : "WRONG", row.verdict.c_str());
    ok = ok && row.ok;
  }
  std::printf("%s: %d renders\n", ok ? "calibrated" : "NOT calibrated", grader.renders());
  return ok ? 0 : 1;
}

}  // namespace cglab::grade
