#include "common/grade/grade.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/gl/program.h"
#include "common/grade/compare.h"
#include "common/os/atomic_file.h"
#include "common/os/process.h"
#include "common/params/params.h"

namespace cglab::grade {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class... T>
std::string format(const char* fmt, T... v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, v...);
  return buf;
}

double round2(double x) { return std::round(x * 100) / 100; }

// A parameter set as the key of its reference render.
std::string setKey(const std::vector<std::string>& set) {
  std::string key;
  for (const auto& w : set) key += w + " ";
  return key;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); !from.empty() && at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

fs::path makeTempDir(const std::string& prefix) {
  std::string t = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(t.data())) throw std::runtime_error("cannot create a folder under " + fs::temp_directory_path().string());
  return t;
}

// The student's view of a render's message: paths in the work folder become the names they submitted.
struct PathNames {
  std::vector<std::pair<std::string, std::string>> map;  // longest prefix first
  std::string operator()(std::string s) const {
    for (const auto& [from, to] : map) replaceAll(s, from, to);
    return s;
  }
};

// What a set measured, in words a student can act on.
std::string describe(const Comparison& c, const GradeTest& t) {
  const Thresholds& l = t.limits;
  std::string s;
  if (t.normal) {
    s += format("  normals: %.2f %% of the %.0f covered pixels fail (full credit up to %.3g %%, none from %.3g %%)\n",
                100 * c.normalShare(), double(c.pixels), 100 * l.fullShare, 100 * l.zeroShare);
    if (c.bent)
      s += format("    %.0f more than %.3g° from the reference's direction (mean %.3g°, max %.3g°)\n", double(c.bent),
                  l.maxAngleDeg, c.meanAngleDeg, c.maxAngleDeg);
    if (c.nonUnit)
      s += format("    %.0f of the wrong length: yours is %.4g to %.4g long, the reference's 1: normalize N\n",
                  double(c.nonUnit), c.minLength, c.maxLength);
    if (c.nonFinite)
      s += format("    %.0f NaN or infinite: guard normalize() against zero-length vectors "
                  "(safeNormalize in common/safe.glsl)\n", double(c.nonFinite));
    if (c.silhouette)
      s += format("    %.0f covered in only one of the two renders: the outline moved (check the vertex positions)\n",
                  double(c.silhouette));
  }
  if (t.color)
    s += format("  colour: %.2f %% of the covered pixels off by more than %.1f/255; PSNR %.1f dB "
                "(full credit from %.3g dB, none at %.3g dB)\n",
                100 * c.colorShare(), l.levels + 0.5, c.psnr, l.fullPsnr, l.zeroPsnr);
  return s;
}

nlohmann::json metricsJson(const Comparison& c) {
  return {{"pixels", c.pixels},           {"normal_fail_share", c.normalShare()}, {"color_fail_share", c.colorShare()},
          {"psnr_db", c.psnr},            {"mean_angle_deg", c.meanAngleDeg},     {"max_angle_deg", c.maxAngleDeg},
          {"min_length", c.minLength},    {"max_length", c.maxLength},            {"silhouette", c.silhouette},
          {"non_finite", c.nonFinite},    {"non_unit", c.nonUnit},                {"bent", c.bent}};
}

fs::path besideResults(const fs::path& results, const std::string& suffix) {
  return results.parent_path() / (results.stem().string() + suffix);
}

}  // namespace

// Time limits: a submission's render may take time_limit_s, or this many times the reference's render of the
// same set where that is longer; the reference, our own code, gets this slack on time_limit_s before its
// render counts as failed (a machine far too busy).
constexpr double kSlowerThanReference = 5, kReferenceSlack = 3;
constexpr size_t kParallelRenders = 2;  // reference renders at once: this machine's cores

struct Grader::Outcome {
  enum Kind { Ok, CompileError, TimedOut, Failed } kind = Failed;
  std::string message;  // one line: what went wrong
  fs::path base;        // BASE.png and BASE.normal.exr when Ok
  double seconds = 0;
};

nlohmann::json gradescopeJson(const GradeResult& r) {
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& t : r.tests) {
    nlohmann::json sets = nlohmann::json::array();
    for (const auto& s : t.sets) {
      nlohmann::json m = s.metrics;
      m["set"] = s.set, m["credit"] = s.credit;
      sets.push_back(m);
    }
    tests.push_back({{"name", t.name},
                     {"score", t.score},
                     {"max_score", t.maxScore},
                     {"status", t.passed() ? "passed" : "failed"},
                     {"output", t.output},
                     {"visibility", "visible"},
                     {"extra_data", {{"id", t.id}, {"seconds", t.seconds}, {"diff_image", t.diffImage}, {"sets", sets}}}});
  }
  return {{"score", r.score},
          {"execution_time", round2(r.seconds)},
          {"output", r.output},
          {"visibility", "visible"},
          {"stdout_visibility", "hidden"},
          {"tests", tests},
          {"extra_data", {{"assignment", r.assignment}, {"max_score", r.maxScore}, {"internal_error", r.internalError},
                          {"binary", r.binary}}}};
}

std::string reportText(const GradeResult& r) {
  std::string s = r.output;
  for (const auto& t : r.tests)
    s += "\n== " + t.name + ": " + format("%.4g / %.4g", t.score, t.maxScore) + (t.passed() ? " (passed)" : " (lost credit)") +
         " ==\n" + t.output;
  return s;
}

Grader::Grader(Assignment a, GradeOptions o) : a_(std::move(a)), o_(std::move(o)), work_(makeTempDir("cglab-grade")) {
  if (o_.timeLimitS > 0) a_.timeLimitS = o_.timeLimitS;
}

Grader::~Grader() {
  std::error_code ec;
  fs::remove_all(work_, ec);
}

double Grader::since(const Clock::time_point& t) const { return std::chrono::duration<double>(t - made_).count(); }

Grader::Pending Grader::start(const fs::path& shaders, const std::vector<std::string>& sets, const fs::path& base,
                              const std::string& kind) {
  std::vector<std::string> argv = {o_.binary, "render", a_.step};
  for (const auto& s : sets) argv.insert(argv.end(), {"--set", s});
  argv.insert(argv.end(), {"--size", std::to_string(a_.width) + "x" + std::to_string(a_.height), "--aov", "normal",
                           "-o", base.string()});
  fs::create_directories(base.parent_path());
  ++renders_;
  // killed when it outlives its time limit (finish): a shader loop that never exits hangs a GPU, and takes
  // minutes on llvmpipe (which ends a loop after 65535 iterations), so the limit is the only way out of one
  return {std::make_shared<Process>(ProcessSpec{.argv = argv,
                                                .env = {"CGLAB_SHADER_DIR=" + shaders.string()},
                                                .stdoutFile = base.string() + ".out",
                                                .stderrFile = base.string() + ".err",
                                                .dieWithParent = true}),
          base, kind};
}

Grader::Outcome Grader::finish(const Pending& p, double limitS) {
  const Finished c = p.child->wait(limitS);
  spans_.push_back({p.kind, since(p.child->started()), since(Clock::now())});
  const std::string base = p.base.string();
  Outcome o;
  o.base = p.base, o.seconds = c.seconds;
  std::string err = slurp(base + ".err");
  err = err.substr(0, err.find('\n'));
  if (err.rfind("cglab: ", 0) == 0) err = err.substr(7);
  const std::string compile = "shader does not compile: ", advice = "; fix the shader (cglab run shows the whole log)";
  if (c.ending == Finished::TimedOut) {
    o.kind = Outcome::TimedOut;
    o.message = format("did not finish within %.3g s (an endless loop?), so it was stopped", limitS);
  } else if (c.ending == Finished::NotStarted) {
    o.message = "cannot run " + o_.binary;
  } else if (c.ending == Finished::Signalled) {
    o.message = "the render crashed (" + std::string(strsignal(c.code)) + ")";
  } else if (c.code == 0 && fs::exists(base + ".png") && fs::exists(base + ".normal.exr")) {
    o.kind = Outcome::Ok;
  } else if (err.rfind(compile, 0) == 0) {
    o.kind = Outcome::CompileError;
    o.message = err.substr(compile.size());
    if (o.message.ends_with(advice)) o.message.resize(o.message.size() - advice.size());
  } else {
    o.message = "the render failed (exit status " + std::to_string(c.code) + "): " + err;
  }
  return o;
}

GradeResult Grader::grade(const fs::path& submission, const fs::path& results) {
  const auto t0 = Clock::now();
  if (!results.empty()) {
    fs::create_directories(results.parent_path().empty() ? "." : results.parent_path());
    GradeResult placeholder;
    placeholder.assignment = a_.id, placeholder.maxScore = a_.maxScore(), placeholder.binary = o_.binary;
    placeholder.output = "The grader stopped before it finished (it crashed or was stopped from outside): this is "
                         "not your score. Ask course staff.";
    writeTextAtomically(results, gradescopeJson(placeholder).dump(2) + "\n");
  }
  GradeResult r;
  r.assignment = a_.id;
  r.maxScore = a_.maxScore();
  r.binary = o_.binary;

  std::vector<std::string> problems;
  std::map<std::string, fs::path> files;
  if (fs::is_directory(submission)) files = findSubmittedFiles(a_, submission, problems);
  else problems.push_back("the submission folder " + submission.string() + " does not exist");
  // the overlay: our shader tree with the student's files in place of ours
  const fs::path dir = work_ / ("submission" + std::to_string(graded_++)), shaders = dir / "shaders";
  PathNames names;
  if (problems.empty()) {
    fs::create_directories(dir);
    fs::copy(gl::shaderRoot(), shaders, fs::copy_options::recursive);
    for (const auto& [f, path] : files) {
      fs::copy_file(path, shaders / f, fs::copy_options::overwrite_existing);
      names.map.emplace_back((shaders / f).string(), path.lexically_relative(submission).string());
    }
    names.map.emplace_back(shaders.string() + "/", "shaders/");
  }

  // The references first, two at a time (the machine's cores), and never beside a submission's render: a
  // student's endless loop beside it would slow the reference, and so stretch the limit scaled from its time.
  std::vector<std::pair<std::string, std::vector<std::string>>> missing;
  for (const GradeTest& t : a_.tests)
    for (const auto& set : t.sets)
      if (problems.empty() && !references_.count(setKey(set)) &&
          std::none_of(missing.begin(), missing.end(), [&](const auto& m) { return m.first == setKey(set); }))
        missing.emplace_back(setKey(set), set);
  for (size_t k = 0; k < missing.size(); k += kParallelRenders) {
    std::vector<std::pair<std::string, Pending>> batch;
    for (size_t j = k; j < std::min(missing.size(), k + kParallelRenders); ++j)
      batch.emplace_back(missing[j].first, start(gl::shaderRoot(), missing[j].second,
                                                 work_ / "reference" / std::to_string(references_.size() + j - k), "reference"));
    for (auto& [key, run] : batch) references_[key] = std::make_shared<Outcome>(finish(run, kReferenceSlack * a_.timeLimitS));
  }

  std::string compileError, renderer;
  double submissionSeconds = 0;  // the submission's renders so far, against submission_limit_s
  bool overBudget = false;
  for (const GradeTest& t : a_.tests) {
    const auto tt = Clock::now();
    TestResult tr;
    tr.id = t.id, tr.name = t.name, tr.maxScore = t.points;
    double credits = 0, worst = 2;
    Render worstRef, worstSub;
    bool outOfTime = false;
    for (size_t i = 0; i < t.sets.size(); ++i) {
      SetResult sr;
      sr.set = t.setTexts[i];
      std::string line = format("set %.0f of %.0f", double(i + 1), double(t.sets.size())) +
                         (sr.set.empty() ? " (defaults)" : " (" + sr.set + ")") + ": ";
      const auto ref = problems.empty() ? references_.at(setKey(t.sets[i])) : nullptr;
      overBudget = overBudget || submissionSeconds >= a_.submissionLimitS;
      std::optional<Pending> subRun;
      if (problems.empty() && !outOfTime && !overBudget && ref->kind == Outcome::Ok)
        subRun = start(shaders, t.sets[i], dir / (t.id + "-" + std::to_string(i)), "submission");
      // a busy machine slows both renders alike: the limit grows with the reference's time, and is cut to
      // what is left of the submission's own limit
      const double limit = std::min(std::max(a_.timeLimitS, kSlowerThanReference * (ref ? ref->seconds : 0)),
                                    a_.submissionLimitS - submissionSeconds);
      const Outcome sub = subRun ? finish(*subRun, limit) : Outcome{};
      submissionSeconds += sub.seconds;
      if (!problems.empty()) {
        sr.output = line + "not graded: see the summary\n";
      } else if (ref->kind != Outcome::Ok) {
        r.internalError = true;
        sr.output = line + "the reference could not be rendered (" + ref->message + "); not your fault: ask course staff\n";
      } else if (!subRun && overBudget) {
        sr.output = line + format("not run: your renders used the whole submission's %.4g s", a_.submissionLimitS) + "\n";
      } else if (!subRun) {
        sr.output = line + "not run: an earlier set ran out of time\n";
      } else {
        sr.metrics = {{"seconds_reference", ref->seconds}, {"seconds_submission", sub.seconds}};
        if (sub.kind == Outcome::Ok) {
          const Render R = loadRender(ref->base.string()), S = loadRender(sub.base.string());
          if (renderer.empty() && R.color.meta.count("cglab.renderer")) renderer = R.color.meta.at("cglab.renderer");
          const Comparison c = compare(R, S, t.limits);
          sr.credit = credit(c, t);
          sr.metrics.update(metricsJson(c));
          sr.output = line + (sr.credit >= 1 ? "full credit\n" : format("%.3g %% credit\n", 100 * sr.credit)) + describe(c, t);
          if (sr.credit < worst) worst = sr.credit, worstRef = R, worstSub = S;
        } else {
          outOfTime = sub.kind == Outcome::TimedOut;
          const std::string message = names(sub.message);
          if (sub.kind == Outcome::CompileError && compileError.empty()) compileError = message;
          sr.output = line + "no credit: " + (sub.kind == Outcome::CompileError ? "your shader does not compile: " : "") + message + "\n";
        }
      }
      credits += sr.credit;
      tr.output += sr.output;
      tr.sets.push_back(sr);
    }
    tr.score = round2(t.points * credits / double(t.sets.size()));
    if (worst < 1 && !t.hint.empty()) tr.output += "hint: " + t.hint + "\n";  // a comparison lost credit
    if (worst < 1 && !results.empty()) {
      const fs::path image = besideResults(results, "." + t.id + ".diff.png");
      writeDiffImage(image.string(), worstRef, worstSub, t);
      tr.diffImage = image.string();
      tr.output += "diff image of the set with the least credit (reference | yours | difference), beside this report: " +
                   image.filename().string() + "\n";
    }
    tr.seconds = secondsSince(tt);
    r.score += tr.score;
    r.tests.push_back(tr);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);  // the submission's renders are compared; the references stay for the next one
  r.score = round2(r.score);
  r.seconds = secondsSince(t0);

  std::string& s = r.output;
  s = a_.id + format(": %.4g / %.4g points", r.score, r.maxScore) + " (step " + a_.step + ", " + a_.title + ")\n";
  if (!problems.empty()) {
    s += "Not graded, every test scores 0:\n";
    for (const auto& p : problems) s += "  " + p + "\n";
  } else if (!compileError.empty()) {
    s += "Your shader does not compile, so every test it runs in scores 0:\n  " + compileError + "\n";
  }
  if (r.internalError) s += "The reference could not be rendered for some sets: the course's problem, not yours; ask course staff.\n";
  if (problems.empty())
    s += format("Rendered here and now, our reference and your shaders, at %dx%d", a_.width, a_.height) +
         (renderer.empty() ? "" : " on " + renderer) +
         format("; every render a process of its own, yours stopped after %.3g s (or 5x the reference's time). "
                "Graded in %.1f s.\n", a_.timeLimitS, r.seconds);
  for (const auto& t : r.tests)
    s += format("  %6.2f / %-6.4g ", t.score, t.maxScore) + (t.passed() ? "passed  " : "FAILED  ") + t.name + "\n";

  if (!results.empty()) {
    writeTextAtomically(besideResults(results, ".report.txt"), reportText(r));
    writeTextAtomically(results, gradescopeJson(r).dump(2) + "\n");
  }
  return r;
}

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
  const bool compiles = kit.result.output.find("does not compile") == std::string::npos;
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

}  // namespace

std::string selfBinary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the running cglab binary (/proc/self/exe): " + ec.message());
  return self.string();
}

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
