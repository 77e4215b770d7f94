#include "common/grade/grade_cmd.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "common/commands/command_line.h"
#include "common/grade/calibration.h"
#include "common/os/atomic_file.h"
#include "common/params/numbers.h"
#include "common/params/params.h"
#include "common/i18n/text.h"

namespace cglab::grade {

namespace fs = std::filesystem;

namespace {

void addTimeLimit(CLI::App& app, std::string& text) {
  app.add_option("--time-limit", text, "seconds a render may take, 0 < S <= 600 (default: the assignment's time_limit_s)")
      ->type_name("S");
}

double timeLimit(const std::string& v) {
  if (v.empty()) return 0;  // the assignment's
  const double s = parseNumber(v).value_or(NAN);  // the whole text a number, in any locale
  if (!(s > 0 && s <= 600))
    throw InputError(trf("--time-limit '%s': give seconds per render, 0 < S <= 600, e.g. --time-limit 10", v.c_str()));
  return s;
}

// The running executable (/proc/self/exe): the CLI's renders run the binary that grades, not the build tree's.
std::string selfBinary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error(trf("cannot find the running cglab binary (/proc/self/exe): %s", ec.message().c_str()));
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
    CLI::App app("A student's shaders scored: written as results.json (Gradescope's format), RESULTS.report.txt and "
                 "RESULTS.TEST.diff.png for every test that lost credit.",
                 "cglab grade");
    describeCommand(app);
    std::vector<std::string> positional;
    std::string out, limit;
    app.add_option("assignment", positional,
                   "the assignment, an id (cglab assignment list) or a folder with assignment.toml; then the folder "
                   "holding the student's files")
        ->type_name("ASSIGNMENT SUBMISSION_DIR");
    app.add_option("-o,--output", out, "the results file, e.g. results.json")->type_name("RESULTS");
    addTimeLimit(app, limit);
    if (!parseCommand(app, args)) return 0;
    const double limitS = timeLimit(limit);
    if (out.empty()) throw InputError(tr("grade: no output given; add -o results.json"));
    failed.assignment = positional.empty() ? "" : positional[0];
    if (positional.size() != 2)
      throw InputError(tr("grade takes an assignment and a submission folder: cglab grade bump submission/ -o results.json"));
    if (!fs::is_directory(positional[1]))
      throw InputError(trf("submission folder '%s' does not exist; give the folder holding the student's files",
                           positional[1].c_str()));
    Assignment assignment = loadAssignment(positional[0]);
    if (!languageChosen() && !assignment.language.empty()) setLanguage(parseLanguage(assignment.language));
    Grader grader(std::move(assignment), {.binary = selfBinary(), .timeLimitS = limitS});
    const GradeResult r = grader.grade(positional[1], results);
    std::printf("%s", reportText(r).c_str());
    std::printf("%s\n", trf("wrote %s", results.c_str()).c_str());
    return r.internalError ? 1 : 0;
  } catch (const std::exception& e) {
    if (results.empty()) throw;
    const bool input = dynamic_cast<const InputError*>(&e) != nullptr;
    failed.output = tr(input ? "Not graded: " : "The grader failed (ask course staff): ") + e.what() + "\n";
    failed.internalError = !input;
    fs::create_directories(results.parent_path().empty() ? "." : results.parent_path());
    writeTextAtomically(results, gradescopeJson(failed).dump(2) + "\n");
    throw;
  }
}

int runAssignmentCmd(const std::vector<std::string>& args) {
  CLI::App app("The assignments, for staff (docs/grading.md).", "cglab assignment");
  describeCommand(app);
  app.require_subcommand(0, 1);
  std::vector<std::string> ids;  // the assignment's id (and, for variant, the variant's name)
  std::string out, limit;
  CLI::App* list = app.add_subcommand("list", "every assignment: id, step, tests, points, title");
  CLI::App* make = app.add_subcommand("make", "the student's starter kit into DIR");
  CLI::App* solution = app.add_subcommand("solution", "the reference submission into DIR, for staff");
  CLI::App* variant = app.add_subcommand("variant", "a calibration rewrite or mutant (variants.toml) as a submission into DIR");
  CLI::App* check = app.add_subcommand("check", "the solution, the starter kit, the rewrites and the mutants graded");
  CLI::App* const actions[] = {list, make, solution, variant, check};
  for (CLI::App* s : {make, solution, check})
    s->add_option("id", ids, "the assignment's id (cglab assignment list)")->type_name("ID");
  variant->add_option("id", ids, "the assignment's id, then the variant's name")->type_name("ID NAME");
  for (CLI::App* s : {make, solution, variant}) s->add_option("-o,--output", out, "the folder to write")->type_name("DIR");
  addTimeLimit(*check, limit);
  const auto action = [&](const CLI::App* s) { return s->get_name() == args[0]; };
  if (!args.empty() && args[0][0] != '-' && std::none_of(std::begin(actions), std::end(actions), action))
    throw InputError(trf("assignment: unknown action '%s'; give list, make, solution, variant or check", args[0].c_str()));
  if (!parseCommand(app, args)) return 0;
  if (app.get_subcommands().empty()) return std::printf("%s", app.help().c_str()), 2;
  const std::string what = app.get_subcommands().front()->get_name();
  if (list->parsed()) {
    bool allLoad = true;
    for (const auto& id : assignmentIds()) {
      try {
        const Assignment as = loadAssignment(id);
        std::printf("%-14s %-6s %3zu tests %5.4g points  %s\n", id.c_str(), as.step.c_str(), as.tests.size(),
                    as.maxScore(), as.title.c_str());
      } catch (const InputError& e) {
        allLoad = false;
        std::printf("%-14s %s\n", id.c_str(), trf("cannot be loaded: %s", e.what()).c_str());
      }
    }
    return allLoad ? 0 : 2;
  }
  if (variant->parsed()) {
    if (ids.size() != 2)
      throw InputError(tr("assignment variant takes an assignment id and a variant name: cglab assignment variant bump cosine -o DIR"));
    if (out.empty()) throw InputError(tr("assignment variant: no output folder given; add -o DIR"));
    const Assignment as = loadAssignment(ids[0]);
    const Variant& v = findVariant(as, ids[1]);
    writeVariant(as, v, out);
    const std::string wrote = v.mutant ? trf("wrote the mutant %s into %s", v.id.c_str(), out.c_str())
                                       : trf("wrote the rewrite %s into %s", v.id.c_str(), out.c_str());
    return std::printf("%s\n", wrote.c_str()), 0;
  }
  if (ids.size() != 1) throw InputError(trf("assignment %s takes one assignment id; see cglab assignment list", what.c_str()));
  const double limitS = timeLimit(limit);
  const Assignment as = loadAssignment(ids[0]);
  if (make->parsed() || solution->parsed()) {
    if (out.empty()) throw InputError(trf("assignment %s: no output folder given; add -o DIR", what.c_str()));
    (make->parsed() ? writeKit : writeSolution)(as, out);
    const std::string wrote = make->parsed() ? trf("wrote the starter kit into %s", out.c_str())
                                             : trf("wrote the reference submission into %s", out.c_str());
    return std::printf("%s\n", wrote.c_str()), 0;
  }
  if (!as.missingChinese.empty()) {
    std::string missing;
    for (const auto& m : as.missingChinese) missing += (missing.empty() ? "" : ", ") + m;
    throw InputError(trf("assignment %s lacks its Chinese (%s); add them (name_zh and hint_zh in its assignment.toml, "
                         "README.zh.md beside it): the course's students read the report and the kit in Chinese",
                         as.id.c_str(), missing.c_str()));
  }
  Grader grader(as, {.binary = selfBinary(), .timeLimitS = limitS});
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
