#include "common/grade/grader.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/gl/program.h"
#include "common/grade/compare.h"
#include "common/i18n/text.h"
#include "common/os/atomic_file.h"
#include "common/os/process.h"
#include "common/os/temp_dir.h"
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

// A parameter set as the key of its reference render.
std::string setKey(const std::vector<std::string>& set) {
  std::string key;
  for (const auto& w : set) key += w + " ";
  return key;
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
                                                // English, whatever the report's language: finish() reads its errors
                                                .env = {"CGLAB_SHADER_DIR=" + shaders.string(), "CGLAB_LANG=en"},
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
    o.message = trf("did not finish within %.3g s (an endless loop?), so it was stopped", limitS);
  } else if (c.ending == Finished::NotStarted) {
    o.message = trf("cannot run %s", o_.binary.c_str());
  } else if (c.ending == Finished::Signalled) {
    o.message = trf("the render crashed (%s)", strsignal(c.code));
  } else if (c.code == 0 && fs::exists(base + ".png") && fs::exists(base + ".normal.exr")) {
    o.kind = Outcome::Ok;
  } else if (err.rfind(compile, 0) == 0) {
    o.kind = Outcome::CompileError;
    o.message = err.substr(compile.size());
    if (o.message.ends_with(advice)) o.message.resize(o.message.size() - advice.size());
  } else {
    o.message = trf("the render failed (exit status %d): %s", c.code, err.c_str());
  }
  return o;
}

GradeResult Grader::grade(const fs::path& submission, const fs::path& results) {
  const auto t0 = Clock::now();
  if (!results.empty()) {
    fs::create_directories(results.parent_path().empty() ? "." : results.parent_path());
    GradeResult placeholder;
    placeholder.assignment = a_.id, placeholder.maxScore = a_.maxScore(), placeholder.binary = o_.binary;
    placeholder.output = tr("The grader stopped before it finished (it crashed or was stopped from outside): this is "
                            "not your score. Ask course staff.");
    writeTextAtomically(results, gradescopeJson(placeholder).dump(2) + "\n");
  }
  GradeResult r;
  r.assignment = a_.id;
  r.maxScore = a_.maxScore();
  r.binary = o_.binary;

  std::vector<std::string> problems;
  std::map<std::string, fs::path> files;
  if (fs::is_directory(submission)) files = findSubmittedFiles(a_, submission, problems);
  else problems.push_back(trf("the submission folder %s does not exist", submission.string().c_str()));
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
    TestResult result;
    result.id = t.id, result.name = t.name.shown(), result.maxScore = t.points;
    double credits = 0, worst = 2;
    Render worstRef, worstSub;
    bool outOfTime = false;
    for (size_t i = 0; i < t.sets.size(); ++i) {
      SetResult sr;
      sr.set = t.setTexts[i];
      std::string line = trf("set %d of %d", int(i + 1), int(t.sets.size())) +
                         (sr.set.empty() ? tr(" (defaults)") : " (" + sr.set + ")") + ": ";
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
        sr.output = line + tr("not graded: see the summary") + "\n";
      } else if (ref->kind != Outcome::Ok) {
        r.internalError = true;
        sr.output = line + trf("the reference could not be rendered (%s); not your fault: ask course staff", ref->message.c_str()) + "\n";
      } else if (!subRun && overBudget) {
        sr.output = line + trf("not run: your renders used the whole submission's %.4g s", a_.submissionLimitS) + "\n";
      } else if (!subRun) {
        sr.output = line + tr("not run: an earlier set ran out of time") + "\n";
      } else {
        sr.metrics = {{"seconds_reference", ref->seconds}, {"seconds_submission", sub.seconds}};
        if (sub.kind == Outcome::Ok) {
          const Render R = loadRender(ref->base.string()), S = loadRender(sub.base.string());
          if (renderer.empty() && R.color.meta.count("cglab.renderer")) renderer = R.color.meta.at("cglab.renderer");
          const Comparison c = compare(R, S, t.limits);
          sr.credit = credit(c, t);
          sr.metrics.update(metricsJson(c));
          sr.output = line + (sr.credit >= 1 ? tr("full credit") : trf("%.3g %% credit", 100 * sr.credit)) + "\n" + describe(c, t);
          if (sr.credit < worst) worst = sr.credit, worstRef = R, worstSub = S;
        } else {
          outOfTime = sub.kind == Outcome::TimedOut;
          const std::string message = names(sub.message);
          if (sub.kind == Outcome::CompileError && compileError.empty()) compileError = message;
          sr.output = line + tr("no credit: ") + (sub.kind == Outcome::CompileError ? tr("your shader does not compile: ") : "") +
                      message + "\n";
        }
      }
      credits += sr.credit;
      result.output += sr.output;
      result.sets.push_back(sr);
    }
    result.score = round2(t.points * credits / double(t.sets.size()));
    if (worst < 1 && !t.hint.en.empty()) result.output += tr("hint: ") + t.hint.shown() + "\n";  // a comparison lost credit
    if (worst < 1 && !results.empty()) {
      const fs::path image = besideResults(results, "." + t.id + ".diff.png");
      writeDiffImage(image.string(), worstRef, worstSub, t);
      result.diffImage = image.string();
      result.output += trf("diff image of the set with the least credit (reference | yours | difference), beside this report: %s",
                       image.filename().string().c_str()) + "\n";
    }
    result.seconds = secondsSince(tt);
    r.score += result.score;
    r.tests.push_back(result);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);  // the submission's renders are compared; the references stay for the next one
  r.score = round2(r.score);
  r.seconds = secondsSince(t0);

  std::string& s = r.output;
  s = trf("%s: %.4g / %.4g points (step %s, %s)", a_.id.c_str(), r.score, r.maxScore, a_.step.c_str(),
          chineseTitleOrWhole(a_.title).c_str()) + "\n";
  if (!problems.empty()) {
    s += tr("Not graded, every test scores 0:") + "\n";
    for (const auto& p : problems) s += "  " + p + "\n";
  } else if (!compileError.empty()) {
    s += tr("Your shader does not compile, so every test it runs in scores 0:") + "\n  " + compileError + "\n";
  }
  if (r.internalError) s += tr("The reference could not be rendered for some sets: the course's problem, not yours; ask course staff.") + "\n";
  if (problems.empty())
    s += (renderer.empty() ? trf("Rendered here and now, our reference and your shaders, at %dx%d", a_.width, a_.height)
                           : trf("Rendered here and now, our reference and your shaders, at %dx%d on %s", a_.width,
                                 a_.height, renderer.c_str())) +
         trf("; every render a process of its own, yours stopped after %.3g s (or 5x the reference's time). "
             "Graded in %.1f s.", a_.timeLimitS, r.seconds) + "\n";
  for (const auto& t : r.tests)
    s += format("  %6.2f / %-6.4g ", t.score, t.maxScore) + padded(tr(t.passed() ? "passed" : "FAILED"), 8) + t.name + "\n";

  if (!results.empty()) {
    writeTextAtomically(besideResults(results, ".report.txt"), reportText(r));
    writeTextAtomically(results, gradescopeJson(r).dump(2) + "\n");
  }
  return r;
}

}  // namespace cglab::grade
