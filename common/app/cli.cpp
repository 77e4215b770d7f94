#include "common/app/cli.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "common/app/figure.h"
#include "common/app/headless.h"
#include "common/app/normalmap_cmd.h"
#include "common/app/sequence.h"
#include "common/app/slides.h"
#include "common/app/tangents_cmd.h"
#include "common/grade/grade_cmd.h"
#include "common/i18n/text.h"
#include "common/os/process.h"

namespace cglab {

namespace {

const char* kUsage =
    "usage: cglab [COMMAND] ...\n"
    "  (none)                          launcher window with a display; exports the figures without one\n"
    "  list                            the steps: id, slug, title\n"
    "  params STEP [--json]            a step's parameters\n"
    "  run STEP [--set k=v]... [--frames N [--screenshot F.png]] [--seconds S] [--frame-log F.json] [--debug]\n"
    "  render STEP [--set k=v]... [--size WxH] [--aov LIST] [--frames N [--dt S] [--filmstrip] [--mp4]] -o PATH\n"
    "  render --from FIG.png -o PATH   re-render a figure from its metadata\n"
    "  export MANIFEST [-o DIR]        every figure the manifest names (default DIR: figures)\n"
    "  slides [-o DIR]                 figures + the HTML deck (and PDF with Chromium) into DIR (slides-out)\n"
    "  bench [STEP...] [--json FILE]   speed / accuracy tables; the measured series as JSON for the plots\n"
    "  normalmap --from-height H.png -o N.png [--scale S] [--method central|sobel|forward] [--bits 8|16]\n"
    "            [--convention gl|dx] [--wrap]   height map to tangent-space normal map\n"
    "  tangents FILE [--json]          generated tangents of every face corner (.obj, .gltf, .glb)\n"
    "  grade ASSIGNMENT SUBMISSION_DIR -o results.json [--time-limit S]   a student's shaders scored\n"
    "  assignment list | make ID -o DIR | solution ID -o DIR | variant ID NAME -o DIR | check ID   assignments, for staff\n"
    "  test                            the whole test suite\n"
    "Any command takes --lang zh|en: the language of the panel, its notes and messages (default: the locale's).\n";

// The arguments after the subcommand: options with values, and positionals.
struct Args {
  std::vector<std::string> positional, sets, aovs;
  std::string out, size, screenshot, from, jsonFile, frameLog;
  int frames = 0;
  double dt = 1.0 / 30, seconds = 0;
  bool json = false, filmstrip = false, mp4 = false;
};

const std::string& argvCmd(const std::vector<std::string>& a) { return a.front(); }

std::string need(const std::vector<std::string>& a, size_t& i) {
  if (i + 1 >= a.size()) throw InputError(a[i] + " needs a value; see cglab --help");
  return a[++i];
}

// The value of option a[i], a finite number of seconds above 0.
double positiveSeconds(const std::vector<std::string>& a, size_t& i, const std::string& fix) {
  const std::string& option = a[i];
  const std::string v = need(a, i);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end || !(x > 0) || !std::isfinite(x)) throw InputError(option + " '" + v + "': give " + fix);
  return x;
}

Args parseArgs(const std::vector<std::string>& a, size_t start) {
  Args r;
  for (size_t i = start; i < a.size(); ++i) {
    const std::string& o = a[i];
    if (o == "--set") r.sets.push_back(need(a, i));
    else if (o == "-o" || o == "--output") r.out = need(a, i);
    else if (o == "--size") r.size = need(a, i);
    else if (o == "--screenshot") r.screenshot = need(a, i);
    else if (o == "--frame-log") r.frameLog = need(a, i);
    else if (o == "--seconds") r.seconds = positiveSeconds(a, i, "how long the window stays open, e.g. --seconds 5");
    else if (o == "--debug") setenv("CGLAB_GL_DEBUG", "1", 1);  // read where the GL context is made
    else if (o == "--from") r.from = need(a, i);
    else if (o == "--json" && argvCmd(a) == "bench") r.jsonFile = need(a, i);
    else if (o == "--filmstrip") r.filmstrip = true;
    else if (o == "--mp4") r.mp4 = true;
    else if (o == "--json") r.json = true;
    else if (o == "--dt") r.dt = positiveSeconds(a, i, "a positive time step in seconds, e.g. --dt 0.04");
    else if (o == "--aov") {
      const std::string list = need(a, i);
      for (size_t s = 0, c; s <= list.size(); s = c + 1) {
        c = list.find(',', s);
        if (c == std::string::npos) c = list.size();
        if (c > s) r.aovs.push_back(list.substr(s, c - s));
      }
    } else if (o == "--frames") {
      const std::string v = need(a, i);
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < 1 || n > 1000000)
        throw InputError("--frames '" + v + "': give a whole number of frames, 1..1000000");
      r.frames = int(n);
    } else if (o.size() > 1 && o[0] == '-')
      throw InputError("unknown option '" + o + "'; see cglab --help");
    else
      r.positional.push_back(o);
  }
  return r;
}

const std::string& oneStep(const Args& a, const char* cmd) {
  if (a.positional.size() != 1)
    throw InputError(std::string(cmd) + " takes one step (an id like 10.1 or a slug); see cglab list");
  return a.positional[0];
}

int list() {
  for (const auto& f : steps()) {
    const StepInfo i = f()->info();
    std::printf("%-6s %-20s %s\n", i.id.c_str(), i.slug.c_str(), i.title.c_str());
  }
  return 0;
}

// The declarations, with each parameter's and choice's display name and meaning in both languages
// (common/i18n/text.h): "label": {"en", "zh"}, "doc_zh", "choice_text": [{"name": {..}, "meaning": {..}}].
int params(const Args& a) {
  PreparedStep s = prepare(oneStep(a, "params"), {});
  const std::string step = s.step->info().id;
  if (a.json) {
    nlohmann::json j = s.params.json();
    auto both = [](const Bilingual& b) { return nlohmann::json{{"en", b.en}, {"zh", b.zh}}; };
    for (size_t k = 0; k < s.params.decls().size(); ++k) {
      const ParamDecl& d = s.params.decls()[k];
      if (const auto l = paramLabel(step, d.name)) j[k]["label"] = both(*l);
      if (const auto zh = chinese(d.doc)) j[k]["doc_zh"] = *zh;
      for (const auto& c : d.choices)
        if (const auto t = choiceText(step, d.name, c))
          j[k]["choice_text"].push_back({{"choice", c}, {"name", both(t->name)}, {"meaning", both(t->meaning)}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  for (const auto& d : s.params.decls())
    std::printf("%-16s %-20s %-5s %-12s %-28s %-9s %s\n", d.name.c_str(), shownLabel(step, d).c_str(),
                d.typeName().c_str(), d.defaultText().c_str(), d.rangeText().c_str(), d.unit.c_str(), tr(d.doc).c_str());
  return 0;
}

int renderCmd(const Args& a) {
  RenderJob job;
  if (!a.from.empty()) {
    if (!a.positional.empty()) throw InputError("render --from takes no step: the figure's metadata names it");
    if (a.out.empty()) throw InputError("render: no output given; add -o PATH (writes PATH.png)");
    const Metadata m = readMetadata(a.from);
    if (m.count("cglab.figure") && a.sets.empty() && a.size.empty()) {  // an exported figure, as it was made
      renderFigure(FigureSpec::fromJsonText(m.at("cglab.figure"), a.from), a.out);
      return std::printf("wrote %s.png\n", a.out.c_str()), 0;
    }
    job = jobFromMetadata(m);
    job.sets.insert(job.sets.end(), a.sets.begin(), a.sets.end());  // explicit --set wins
  } else {
    job.step = oneStep(a, "render");
    job.sets = a.sets;
  }
  if (!a.size.empty()) parseSize(a.size, job.width, job.height);
  job.aovs = a.aovs;
  job.out = a.out;
  job.frames = a.frames;
  job.dt = a.dt;
  if ((a.filmstrip || a.mp4) && job.frames < 2)
    throw InputError("--filmstrip and --mp4 need a sequence: add --frames N (N >= 2)");
  if (a.mp4 && !haveFfmpeg()) throw InputError("--mp4 needs ffmpeg: apt-get install ffmpeg (or drop --mp4)");
  if (a.filmstrip) checkFilmstrip(job.frames, job.width, job.height, FilmstripSpec{});  // before any frame exists
  std::vector<std::string> written = render(job);
  if (job.frames > 0) {
    try {  // a strip or film that fails takes the frames with it: a failed sequence leaves nothing
      if (a.filmstrip) {
        written.push_back(job.out + ".filmstrip.png");
        writeFilmstrip(job.out, job.frames, FilmstripSpec{}, written.back());
      }
      if (a.mp4) {
        written.push_back(job.out + ".mp4");
        writeMp4(job.out, job.frames, 1 / job.dt, written.back());
      }
    } catch (...) {
      removeFiles(written);
      throw;
    }
    std::printf("wrote %s.0000.png ... %s.%04d.png\n", job.out.c_str(), job.out.c_str(), job.frames - 1);
    if (a.filmstrip) std::printf("wrote %s.filmstrip.png\n", job.out.c_str());
    if (a.mp4) std::printf("wrote %s.mp4\n", job.out.c_str());
    return 0;
  }
  std::printf("wrote %s.png", job.out.c_str());
  for (const auto& v : job.aovs) std::printf(" %s.%s.exr", job.out.c_str(), v.c_str());
  std::printf("\n");
  return 0;
}

// ctest's exit status is the command's
int testCmd() {
  std::fflush(stdout);
  const Finished ctest = runProcess({.argv = {"ctest", "--test-dir", CGLAB_BUILD_DIR, "--output-on-failure", "-j2"}});
  if (ctest.ending == Finished::Exited) return ctest.code;
  std::fprintf(stderr, "cglab test: %s\n", ctest.ending == Finished::NotStarted ? "cannot run ctest" : "ctest was killed");
  return 1;
}

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d && *d) || (w && *w);
}

}  // namespace

void parseSize(const std::string& text, int& w, int& h) {
  int a = 0, b = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &a, &b, &tail) != 2 || a < 1 || b < 1 || a > 16384 || b > 16384)
    throw InputError("--size '" + text + "': give WIDTHxHEIGHT, each 1..16384, e.g. --size 640x480");
  w = a, h = b;
}

int runCli(const std::vector<std::string>& args) {
  try {
    // --lang zh|en, anywhere: the language of the panel, the notes and the messages (else the locale's)
    std::vector<std::string> argv;
    for (size_t k = 0; k < args.size(); ++k) {
      if (args[k] != "--lang") {
        argv.push_back(args[k]);
        continue;
      }
      if (k + 1 == args.size()) throw InputError("--lang needs a value: zh (中文) or en (English)");
      setLanguage(parseLanguage(args[++k]));
    }
    if (argv.empty()) {
      if (haveDisplay()) return runWindow({});
      std::vector<std::string> exportArgs = {"export", CGLAB_SOURCE_DIR "/slides/figures.toml", "-o", "figures"};
      std::printf("no display: exporting the chapter's figures headless into ./figures\n");
      return runCli(exportArgs);
    }
    const std::string& cmd = argv[0];
    if (cmd == "-h" || cmd == "--help" || cmd == "help") return std::printf("%s", kUsage), 0;
    if (cmd == "normalmap") return runNormalmapCmd({argv.begin() + 1, argv.end()});  // has its own options
    if (cmd == "tangents") return runTangentsCmd({argv.begin() + 1, argv.end()});
    if (cmd == "grade") return grade::runGradeCmd({argv.begin() + 1, argv.end()});
    if (cmd == "assignment") return grade::runAssignmentCmd({argv.begin() + 1, argv.end()});
    const Args a = parseArgs(argv, 1);
    if (cmd == "list") return list();
    if (cmd == "params") return params(a);
    if (cmd == "render") return renderCmd(a);
    if (cmd == "run") {
      if (a.frames > 0 && a.screenshot.empty() == false && a.screenshot.size() < 5)
        throw InputError("--screenshot '" + a.screenshot + "': give a file name ending in .png");
      return runWindow({oneStep(a, "run"), a.sets, a.frames, a.screenshot, a.seconds, a.frameLog});
    }
    if (cmd == "bench") return runBench(a.positional, a.jsonFile);
    if (cmd == "slides") return runSlides(a.out.empty() ? "slides-out" : a.out);
    if (cmd == "export") {
      if (a.positional.size() != 1) throw InputError("export takes one manifest, e.g. cglab export slides/figures.toml -o figures");
      return runExport(a.positional[0], a.out.empty() ? "figures" : a.out);
    }
    if (cmd == "test") return testCmd();
    throw InputError("unknown command '" + cmd + "'; commands: list, params, run, render, export, slides, bench, normalmap, tangents, grade, assignment, test");
  } catch (const InputError& e) {
    std::fprintf(stderr, "cglab: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace cglab
