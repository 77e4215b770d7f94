#include "common/commands/cli.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/commands/command_line.h"
#include "common/commands/figure.h"
#include "common/commands/headless.h"
#include "common/commands/normalmap_cmd.h"
#include "common/commands/web_cmd.h"
#include "common/commands/sequence.h"
#include "common/commands/slides.h"
#include "common/commands/tangents_cmd.h"
#include "common/gl/tier.h"
#include "common/grade/grade_cmd.h"
#include "common/i18n/text.h"
#include "common/os/process.h"
#include "common/params/numbers.h"

namespace cglab {

namespace {

// The value of `option`, a finite number of seconds above 0.
double positiveSeconds(const std::string& option, const std::string& v, const std::string& fix) {
  const double x = parseNumber(v).value_or(NAN);  // the whole text a number, in any locale
  if (!(x > 0) || !std::isfinite(x))
    throw InputError(trf("%s '%s': give %s", option.c_str(), v.c_str(), tr(fix).c_str()));
  return x;
}

int frameCount(const std::string& v) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end || n < 1 || n > 1000000)
    throw InputError(trf("--frames '%s': give a whole number of frames, 1..1000000", v.c_str()));
  return int(n);
}

const std::string& oneStep(const std::vector<std::string>& steps, const char* cmd) {
  if (steps.size() != 1)
    throw InputError(trf("%s takes one step (an id like 10.1 or a slug); see cglab list", cmd));
  return steps[0];
}

void addStep(CLI::App& app, std::vector<std::string>& steps) {
  app.add_option("step", steps, "the step: an id like 10.1 or a slug (cglab list)")->type_name("STEP");
}

void addSets(CLI::App& app, std::vector<std::string>& sets) {
  app.add_option("--set", sets, "a parameter's value (cglab params STEP lists them); repeat for more")
      ->type_name("NAME=VALUE");
}

int listCmd(const std::vector<std::string>& args) {
  CLI::App app("The steps: id, slug, title.", "cglab list");
  describeCommand(app);
  if (!parseCommand(app, args)) return 0;
  for (const auto& f : steps()) {
    const StepInfo i = f()->info();
    std::printf("%-6s %-20s %s\n", i.id.c_str(), i.slug.c_str(), shownTitle(i.title).c_str());
  }
  return 0;
}

// The declarations, with each parameter's and choice's display name and meaning in both languages
// (common/i18n/text.h): "label": {"en", "zh"}, "doc_zh", "choice_text": [{"name": {..}, "meaning": {..}}].
int paramsCmd(const std::vector<std::string>& args) {
  CLI::App app("A step's parameters: name, label, type, default, range, unit, meaning.", "cglab params");
  describeCommand(app);
  std::vector<std::string> stepArgs;
  bool json = false;
  addStep(app, stepArgs);
  addJsonFlag(app, json);
  if (!parseCommand(app, args)) return 0;
  PreparedStep s = prepare(oneStep(stepArgs, "params"), {});
  const std::string step = s.step->info().id;
  if (json) {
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
  // Columns as wide as their widest cell, counted in terminal columns (a Chinese character takes two), so
  // that they line up in both languages; the meaning last, unpadded.
  std::vector<std::array<std::string, 7>> rows;
  for (const auto& d : s.params.decls())
    rows.push_back({d.name, shownLabel(step, d), d.typeName(), d.defaultText(), d.rangeText(), d.unit, tr(d.doc)});
  std::array<size_t, 6> widths{};
  for (const auto& r : rows)
    for (size_t c = 0; c < widths.size(); ++c) widths[c] = std::max(widths[c], displayWidth(r[c]));
  for (const auto& r : rows) {
    std::string line;
    for (size_t c = 0; c < widths.size(); ++c) line += padded(r[c], widths[c]) + " ";
    std::printf("%s%s\n", line.c_str(), r[6].c_str());
  }
  return 0;
}

int runCmd(const std::vector<std::string>& args) {
  CLI::App app("A step in a window, its panel beside it.", "cglab run");
  describeCommand(app);
  std::vector<std::string> stepArgs;
  WindowOptions w;
  std::string frames, seconds;
  bool debug = false;
  addStep(app, stepArgs);
  addSets(app, w.sets);
  app.add_option("--frames", frames, "exit after N frames, every one drawn (1..1000000)")->type_name("N");
  app.add_option("--screenshot", w.screenshot, "with --frames: the window saved after the last frame")->type_name("F.png");
  app.add_option("--seconds", seconds, "close the window after S seconds")->type_name("S");
  app.add_option("--frame-log", w.frameLog, "every frame drawn, as JSON, written at exit")->type_name("F.json");
  app.add_option("--panel-log", w.panelLog, "what the panel showed last, as JSON, written at exit")->type_name("F.json");
  app.add_flag("--fresh", w.fresh, "start from the defaults, not from the values kept when the window last quit");
  app.add_flag("--debug", debug, "a GL debug context: every GL error and warning printed");
  if (!parseCommand(app, args)) return 0;
  if (!frames.empty()) w.frames = frameCount(frames);
  if (!seconds.empty()) w.seconds = positiveSeconds("--seconds", seconds, "how long the window stays open, e.g. --seconds 5");
  if (debug) setEnvironment("CGLAB_GL_DEBUG", "1");  // read where the GL context is made
  if (w.frames > 0 && !w.screenshot.empty() && w.screenshot.size() < 5)
    throw InputError(trf("--screenshot '%s': give a file name ending in .png", w.screenshot.c_str()));
  w.step = oneStep(stepArgs, "run");
  return runWindow(w);
}

int renderCmd(const std::vector<std::string>& args) {
  CLI::App app("A step rendered headless into PATH.png (and PATH.AOV.exr, or a sequence PATH.NNNN.png).", "cglab render");
  describeCommand(app);
  std::vector<std::string> stepArgs, sets;
  std::string out, size, aovList, from, frames, dt;
  bool filmstrip = false, mp4 = false, counters = false, link = false;
  std::string site = "index.html";
  addStep(app, stepArgs);
  addSets(app, sets);
  app.add_option("-o,--output", out, "the output's base path: writes PATH.png")->type_name("PATH");
  app.add_option("--size", size, "the image size, each side 1..16384 (default 640x480)")->type_name("WxH");
  app.add_option("--aov", aovList, "also the named buffers as PATH.NAME.exr, comma-separated (normal, geonormal, ...)")
      ->type_name("LIST");
  app.add_option("--frames", frames, "a sequence of N frames, PATH.0000.png on (1..1000000)")->type_name("N");
  app.add_option("--dt", dt, "with --frames: seconds between frames (default 1/30)")->type_name("S");
  app.add_flag("--filmstrip", filmstrip, "with --frames: the frames side by side in PATH.filmstrip.png");
  app.add_flag("--mp4", mp4, "with --frames: the sequence as PATH.mp4 (ffmpeg)");
  app.add_option("--from", from, "re-render a figure from the metadata of its PNG (no step then)")->type_name("FIG.png");
  app.add_flag("--counters", counters, "also PATH.counters.json: the frame measured, its counters and the panel's notes");
  app.add_flag("--link", link, "with --from: print the address of the browser's page that shows the figure live (no render)");
  app.add_option("--site", site, "with --link: the site's page, e.g. https://host/cglab/ (default: index.html)")->type_name("URL");
  if (!parseCommand(app, args)) return 0;
  if (link && from.empty()) throw InputError(tr("--link needs --from FIG.png, the figure whose parameters it links"));
  if (link) {  // the figure's step and values as the browser's page opens them (docs/web.md)
    const Metadata m = readMetadata(from);
    FigureSpec f;
    if (m.count("cglab.figure")) {
      f = FigureSpec::fromJsonText(m.at("cglab.figure"), from);
    } else {
      const RenderJob made = jobFromMetadata(m);
      f.step = made.step, f.sets = made.sets;
    }
    f.sets.insert(f.sets.end(), sets.begin(), sets.end());
    return std::printf("%s%s\n", site.c_str(), figureAddress(f).c_str()), 0;
  }

  RenderJob job;
  if (!from.empty()) {
    if (!stepArgs.empty()) throw InputError(tr("render --from takes no step: the figure's metadata names it"));
    if (out.empty()) throw InputError(tr("render: no output given; add -o PATH (writes PATH.png)"));
    const Metadata m = readMetadata(from);
    if (m.count("cglab.figure") && sets.empty() && size.empty()) {  // an exported figure, as it was made
      renderFigure(FigureSpec::fromJsonText(m.at("cglab.figure"), from), out);
      return std::printf("%s\n", trf("wrote %s", (out + ".png").c_str()).c_str()), 0;
    }
    job = jobFromMetadata(m);
    job.sets.insert(job.sets.end(), sets.begin(), sets.end());  // explicit --set wins
  } else {
    job.step = oneStep(stepArgs, "render");
    job.sets = sets;
  }
  if (!size.empty()) parseSize(size, job.width, job.height);
  job.aovs.clear();  // the buffers, the frames and their step as given here, not as a figure's metadata says
  for (size_t s = 0, c; s <= aovList.size(); s = c + 1) {
    c = aovList.find(',', s);
    if (c == std::string::npos) c = aovList.size();
    if (c > s) job.aovs.push_back(aovList.substr(s, c - s));
  }
  job.out = out;
  job.counters = counters;
  job.frames = frames.empty() ? 0 : frameCount(frames);
  job.dt = dt.empty() ? 1.0 / 30 : positiveSeconds("--dt", dt, "a positive time step in seconds, e.g. --dt 0.04");
  if ((filmstrip || mp4) && job.frames < 2)
    throw InputError(tr("--filmstrip and --mp4 need a sequence: add --frames N (N >= 2)"));
  if (mp4 && !haveFfmpeg()) throw InputError(tr("--mp4 needs ffmpeg: apt-get install ffmpeg (or drop --mp4)"));
  if (filmstrip) checkFilmstrip(job.frames, job.width, job.height, FilmstripSpec{});  // before any frame exists
  std::vector<std::string> written = render(job);
  if (job.frames > 0) {
    try {  // a strip or film that fails takes the frames with it: a failed sequence leaves nothing
      if (filmstrip) {
        written.push_back(job.out + ".filmstrip.png");
        writeFilmstrip(job.out, job.frames, FilmstripSpec{}, written.back());
      }
      if (mp4) {
        written.push_back(job.out + ".mp4");
        writeMp4(job.out, job.frames, 1 / job.dt, written.back());
      }
    } catch (...) {
      removeFiles(written);
      throw;
    }
    const std::string wrote = trf("wrote %s.0000.png ... %s.%04d.png", job.out.c_str(), job.out.c_str(), job.frames - 1);
    std::printf("%s\n", wrote.c_str());
    if (filmstrip) std::printf("%s\n", trf("wrote %s", (job.out + ".filmstrip.png").c_str()).c_str());
    if (mp4) std::printf("%s\n", trf("wrote %s", (job.out + ".mp4").c_str()).c_str());
    return 0;
  }
  std::string files = job.out + ".png";
  for (const auto& v : job.aovs) files += " " + job.out + "." + v + ".exr";
  if (job.counters) files += " " + job.out + ".counters.json";
  std::printf("%s\n", trf("wrote %s", files.c_str()).c_str());
  return 0;
}

int exportCmd(const std::vector<std::string>& args) {
  CLI::App app("Every figure a manifest names (slides/figures.toml), rendered headless into DIR.", "cglab export");
  describeCommand(app);
  std::vector<std::string> manifests;
  std::string out = "figures";
  app.add_option("manifest", manifests, "the figure manifest, e.g. slides/figures.toml")->type_name("MANIFEST");
  app.add_option("-o,--output", out, "the folder the figures go into (default: figures)")->type_name("DIR");
  if (!parseCommand(app, args)) return 0;
  if (manifests.size() != 1) throw InputError(tr("export takes one manifest, e.g. cglab export slides/figures.toml -o figures"));
  return runExport(manifests[0], out);
}

int slidesCmd(const std::vector<std::string>& args) {
  CLI::App app("The figures, the benches the deck names, the plots, and the HTML and PDF deck, into DIR.", "cglab slides");
  describeCommand(app);
  std::string out = "slides-out";
  std::string site = "web/index.html";
  app.add_option("-o,--output", out, "the folder everything goes into (default: slides-out)")->type_name("DIR");
  app.add_option("--site", site, "the browser's page each figure links to, live (default: web/index.html, the site "
                 "`cglab web -o DIR/web` puts beside the deck)")->type_name("URL");
  if (!parseCommand(app, args)) return 0;
  return runSlides(out, site);
}

int benchCmd(const std::vector<std::string>& args) {
  CLI::App app("Speed and accuracy tables (not a test): every benchmark, or those named.", "cglab bench");
  describeCommand(app);
  std::vector<std::string> names;
  std::string series;
  bool json = false;
  app.add_option("bench", names, "a step (id or slug) or a benchmark's name (speed, export, grade)")->type_name("STEP");
  app.add_option("-o,--output", series, "the measured series as JSON into FILE (slides/plots.py draws them)")
      ->type_name("FILE");
  app.add_flag("--json", json, "print the measured series as JSON on stdout instead of the text tables");
  if (!parseCommand(app, args)) return 0;
  return runBench(names, series, json);
}

// ctest's exit status is the command's
int testCmd(const std::vector<std::string>& args) {
  CLI::App app("The whole test suite (ctest in the build folder).", "cglab test");
  describeCommand(app);
  if (!parseCommand(app, args)) return 0;
  std::fflush(stdout);
  const Finished ctest = runProcess({.argv = {"ctest", "--test-dir", CGLAB_BUILD_DIR, "--output-on-failure", "-j2"}});
  if (ctest.ending == Finished::Exited) return ctest.code;
  std::fprintf(stderr, "cglab test: %s\n",
               tr(ctest.ending == Finished::NotStarted ? "cannot run ctest" : "ctest was killed").c_str());
  return 1;
}

struct Command {
  const char* name;
  const char* summary;
  std::function<int(const std::vector<std::string>&)> run;  // the arguments after the command's name
};

const std::vector<Command>& commands() {
  static const std::vector<Command> c = {
      {"list", "the steps: id, slug, title", listCmd},
      {"params", "a step's parameters (--json: the declarations)", paramsCmd},
      {"run", "a step in a window", runCmd},
      {"render", "a step rendered headless into PNG (and EXR buffers, sequences)", renderCmd},
      {"export", "every figure a manifest names", exportCmd},
      {"slides", "figures, benches, plots and the HTML and PDF deck", slidesCmd},
      {"bench", "speed / accuracy tables; the measured series as JSON for the plots", benchCmd},
      {"normalmap", "a height map to a tangent-space normal map", runNormalmapCmd},
      {"tangents", "the generated tangents of every face corner of a mesh", runTangentsCmd},
      {"web", "the course in the browser: the site (--serve: served on 127.0.0.1)", runWebCmd},
      {"grade", "a student's shaders scored into Gradescope's results.json", grade::runGradeCmd},
      {"assignment", "the assignments, for staff: list, make, solution, variant, check", grade::runAssignmentCmd},
      {"test", "the whole test suite", testCmd},
  };
  return c;
}

int topHelp() {
  CLI::App top("CG Lab. Without a command: the launcher window with a display, the figures exported headless "
               "into ./figures without one. `cglab COMMAND --help` gives a command's options.",
               "cglab");
  top.footer("Any command takes --lang zh|en: the language of the panel, its notes and messages (default: the locale's).\n"
             "Any command takes --gl auto|4.5|4.1|es3.0: the OpenGL tier it draws with (default: the best the machine has).\n"
             "Exit status: 0 done, 2 bad input, 1 internal failure.");
  for (const Command& c : commands()) top.add_subcommand(c.name, c.summary);
  std::printf("%s", top.help().c_str());
  return 0;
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
    throw InputError(trf("--size '%s': give WIDTHxHEIGHT, each 1..16384, e.g. --size 640x480", text.c_str()));
  w = a, h = b;
}

int runCli(const std::vector<std::string>& args) {
  try {
    // --lang zh|en, anywhere: the language of the panel, the notes and the messages (else the locale's), taken
    // first so that every message after it, --gl's too, is in that language
    std::vector<std::string> rest, argv;
    for (size_t k = 0; k < args.size(); ++k) {
      if (args[k] != "--lang") {
        rest.push_back(args[k]);
        continue;
      }
      if (k + 1 == args.size()) throw InputError(tr("--lang needs a value: zh (中文) or en (English)"));
      setLanguage(parseLanguage(args[++k]));
      setEnvironment("CGLAB_LANG", args[k]);  // chosen: for languageChosen(), and for the children it starts
    }
    // --gl auto|4.5|4.1|es3.0, anywhere: the GL tier everything draws with (else the best the machine has)
    for (size_t k = 0; k < rest.size(); ++k) {
      if (rest[k] != "--gl") {
        argv.push_back(rest[k]);
        continue;
      }
      if (k + 1 == rest.size()) throw InputError(tr("--gl needs a value: auto, 4.5, 4.1 or es3.0"));
      const std::string tier = rest[++k];
      if (tier != "auto" && !gl::tierOfOption(tier))
        throw InputError(trf("--gl %s: give auto, 4.5 (GL 4.5 core), 4.1 (GL 4.1 core, macOS) or es3.0 (OpenGL ES 3.0, WebGL2)",
                            tier.c_str()));
      gl::requestTier(gl::tierOfOption(tier));
    }
    if (argv.empty()) {
      if (haveDisplay()) return runWindow({});
      std::printf("%s\n", tr("no display: exporting the chapter's figures headless into ./figures").c_str());
      return runCli({"export", CGLAB_SOURCE_DIR "/slides/figures.toml", "-o", "figures"});
    }
    const std::string& cmd = argv[0];
    if (cmd == "-h" || cmd == "--help" || cmd == "help") return topHelp();
    std::string names;
    for (const Command& c : commands()) {
      if (cmd == c.name) return c.run({argv.begin() + 1, argv.end()});
      names += (names.empty() ? "" : ", ") + std::string(c.name);
    }
    throw InputError(trf("unknown command '%s'; commands: %s (cglab --help)", cmd.c_str(), names.c_str()));
  } catch (const InputError& e) {
    std::fprintf(stderr, "cglab: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: %s\n", trf("internal error: %s", e.what()).c_str());
    return 1;
  }
}

}  // namespace cglab
