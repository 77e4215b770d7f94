#include "common/commands/slides.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/commands/cli.h"
#include "common/commands/figure.h"
#include "common/commands/image_files.h"
#include "common/i18n/text.h"
#include "common/os/atomic_file.h"
#include "common/os/environment.h"
#include "common/os/process.h"
#include "common/bench/bench.h"
#include "common/params/params.h"

namespace cglab {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

// The lines of a source file from the first one containing `first` to the next one containing `last`
// (the whole file when both are empty), as a fenced code block. Text anchors, not line numbers, so that an
// edit elsewhere in the shader cannot shift what a slide shows.
std::string codeBlock(const fs::path& file, const std::string& first, const std::string& last, const std::string& at) {
  std::istringstream in(readText(file));
  std::string line, body;
  bool inside = first.empty(), done = false;
  while (!done && std::getline(in, line)) {
    if (!inside && line.find(first) != std::string::npos) inside = true;
    if (!inside) continue;
    done = !last.empty() && line.find(last) != std::string::npos;
    // a grading marker (`// TODO(bump) begin`, docs/grading.md) is for the grader, not for the slide
    static const std::regex marker(R"(^\s*// TODO\([a-z_]+\) (begin|end)\s*$)");
    if (std::regex_match(line, marker)) continue;
    body += line + "\n";
  }
  if (body.empty() || (!last.empty() && !done))
    throw InputError(trf("%s: %s has no lines from \"%s\" to \"%s\"; fix the anchors", at.c_str(), file.c_str(), first.c_str(),
                         last.c_str()));
  const std::string lang = file.extension() == ".cpp" || file.extension() == ".h" ? "cpp" : "glsl";
  return "```" + lang + "\n" + body + "```\n";
}

}  // namespace

namespace {

// `{{10.4_mip_bias[mip=toksvig].bias_percent:%.1f}}`: the field of a recorded series (the row whose `mip` is
// "toksvig") or object (`{{10.3_normal_maps.slope_ratio:%.1f}}`), optionally scaled (`*100`), printed with the
// format. Without `measured` only the form is checked.
std::string measuredNumbers(const std::string& line, const nlohmann::json* measured, const std::string& at) {
  static const std::regex number(R"(\{\{([A-Za-z0-9_.]+?)(?:\[([a-z_]+)=([^\]]+)\])?\.([a-z_0-9]+)(?:\*([0-9.]+))?:(%\.[0-9][fg])\}\})");
  std::string out;
  auto begin = line.cbegin();
  size_t placeholders = 0;
  for (std::sregex_iterator it(line.begin(), line.end(), number), end; it != end; ++it, ++placeholders) {
    const std::smatch& m = *it;
    out += std::string(begin, m[0].first);
    begin = m[0].second;
    if (!measured) {
      out += m[0].str();
      continue;
    }
    const std::string key = m[1], field = m[4],
                      missing = trf("%s: %s is not in what the benches recorded; name the bench that records '%s' in the "
                                    "slide's notes (`cglab bench ID`)",
                                    at.c_str(), m[0].str().c_str(), key.c_str());
    if (!measured->contains(key)) throw InputError(missing);
    const nlohmann::json* row = &(*measured)[key];
    if (m[2].matched) {  // the row of a series whose field m[2] is m[3]
      const nlohmann::json* found = nullptr;
      for (const auto& r : *row) {
        const auto v = r.find(m[2].str());
        if (v != r.end() && (v->is_string() ? *v == m[3].str() : v->is_number() && std::strtod(m[3].str().c_str(), nullptr) == v->get<double>()))
          found = &r;
      }
      if (!found) throw InputError(missing);
      row = found;
    }
    if (!row->is_object() || !row->contains(field) || !(*row)[field].is_number()) throw InputError(missing);
    const double v = (*row)[field].get<double>() * (m[5].matched ? std::stod(m[5].str()) : 1.0);
    char buf[64];
    std::snprintf(buf, sizeof buf, m[6].str().c_str(), v);
    out += buf;
  }
  size_t opened = 0;
  for (size_t k = line.find("{{"); k != std::string::npos; k = line.find("{{", k + 2)) ++opened;
  if (opened != placeholders)
    throw InputError(trf("%s: a {{...}} that is not a measured number %s; fix it", at.c_str(),  // the form has a %: a value
                         "{{KEY[name=value].field*scale:%.Nf}}"));
  return out + std::string(begin, line.cend());
}

}  // namespace

std::string resolveDeck(const std::string& deckPath, const std::string& figureDir, const std::string& plotDir,
                        const std::vector<std::string>& figureIds, bool inlineFigures, const nlohmann::json* measured,
                        const std::map<std::string, std::string>& liveLinks) {
  static const std::regex code(R"re(^<!--\s*code:\s*(\S+)(?:\s+"([^"]*)"\s+"([^"]*)")?\s*-->\s*$)re");
  static const std::regex figure(R"(!\[([^\]]*)\]\((figure|plot|animation):([^)\s]+)\))");
  const std::string plotScript = readText(CGLAB_SOURCE_DIR "/slides/plots.py");
  if (!fs::exists(deckPath)) throw InputError(trf("deck '%s' does not exist", deckPath.c_str()));
  std::istringstream in(readText(deckPath));
  std::string line, out;
  int n = 0;
  while (std::getline(in, line)) {
    const std::string at = deckPath + ":" + std::to_string(++n);
    std::smatch m;
    if (std::regex_match(line, m, code)) {
      const fs::path file = fs::path(CGLAB_SOURCE_DIR) / m[1].str();
      if (!fs::is_regular_file(file)) throw InputError(trf("%s: code file %s does not exist", at.c_str(), m[1].str().c_str()));
      out += codeBlock(file, m[2].str(), m[3].str(), at);
      continue;
    }
    std::string resolved;
    auto begin = line.cbegin();
    for (std::sregex_iterator it(line.begin(), line.end(), figure), end; it != end; ++it) {
      const bool isPlot = (*it)[2] == "plot";
      const std::string id = (*it)[3];
      if (!isPlot && std::find(figureIds.begin(), figureIds.end(), id) == figureIds.end())
        throw InputError(trf("%s: figure '%s' is not in slides/figures.toml; add it there or fix the id", at.c_str(), id.c_str()));
      if (isPlot && plotScript.find("\"" + id + "\"") == std::string::npos)
        throw InputError(trf("%s: plot '%s' is not one slides/plots.py draws; add it to PLOTS or fix the key", at.c_str(),
                             id.c_str()));
      const bool isAnimation = (*it)[2] == "animation";  // a figure's sequence as an animated GIF
      const fs::path png = fs::path(isPlot ? plotDir : figureDir) / (id + (isAnimation ? ".gif" : ".png"));
      if (inlineFigures && !fs::exists(png))
        throw InputError(trf(isPlot ? "%s: plot '%s' was not made in %s" : "%s: figure '%s' was not made in %s", at.c_str(),
                             id.c_str(), png.parent_path().c_str()));
      const std::string mime = isAnimation ? "image/gif" : "image/png";
      const std::string src = inlineFigures ? "data:" + mime + ";base64," + base64(readText(png)) : png.string();
      const std::string image = "![" + (*it)[1].str() + "](" + src + ")";
      const auto live = isPlot ? liveLinks.end() : liveLinks.find(id);
      resolved += std::string(begin, (*it)[0].first) + (live == liveLinks.end() ? image : "[" + image + "](" + live->second + ")");
      begin = (*it)[0].second;
    }
    out += measuredNumbers(resolved + std::string(begin, line.cend()), measured, at) + "\n";
  }
  return out;
}

namespace {

const char* kChromium = "/usr/bin/chromium";

// Marp CLI: pinned, installed once into the build tree (npm registry), never committed. The install goes into
// a folder of this process's own and is renamed into place whole: two builds of a deck at once (the tests run
// two at a time) each installed into the same folder, and one ran Marp from a tree the other was still
// writing (its mathjax without mhchemparser). The folder, once there, is a whole install.
std::string marpCli() {
  const fs::path tools = CGLAB_BUILD_DIR "/slides-tools";
  const std::string marp = (tools / "node_modules/.bin/marp").string();
  if (fs::exists(tools)) return marp;
  const fs::path mine = tools.string() + ".tmp-" + std::to_string(processId());
  fs::remove_all(mine);
  if (!runProcess({.argv = {"npm", "install", "--silent", "--no-audit", "--no-fund", "--prefix", mine.string(),
                            "@marp-team/marp-cli@4.5.1"},
                   .stdoutToStderr = true})
           .succeeded()) {
    fs::remove_all(mine);
    throw InputError(tr("Marp CLI could not be installed with npm (@marp-team/marp-cli@4.5.1); install npm (apt-get install "
                        "npm) and check access to its registry"));
  }
  std::error_code taken;  // another build put its whole install there first: that one is used
  fs::rename(mine, tools, taken);
  if (taken) fs::remove_all(mine);
  return marp;
}

void runMarp(const std::string& marp, const std::vector<std::string>& args, const std::string& md, const std::string& out) {
  writeAtomically(out, [&](const std::string& tmp) {
    std::vector<std::string> argv = {marp, "--no-stdin"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {md, "-o", tmp});
    if (!runProcess({.argv = argv, .env = {"CHROME_PATH=" + std::string(kChromium)}, .stdoutFile = "/dev/null",
                     .stderrFile = out + ".log"})
             .succeeded())
      throw std::runtime_error(trf("marp failed building %s; see %s.log", out.c_str(), out.c_str()));
  });
  fs::remove(out + ".log");
}

// Lays every slide out in headless Chromium, at the slide's own 1280x720, and lists each one whose content
// reaches past the slide's edges or is scrolled inside a box (a code block too wide): the slide's number,
// its heading, by how many slide pixels and which element.
const char* kFitScript = R"js(
addEventListener('load', () => document.fonts.ready.then(() => {
  const bad = [];
  document.querySelectorAll('svg[data-marpit-svg] > foreignObject > section').forEach((s, i) => {
    const r = s.getBoundingClientRect(), k = r.height / 720;
    let worst = 0, what = '';
    for (const e of s.querySelectorAll('*')) {
      const b = e.getBoundingClientRect();
      if (b.width === 0 && b.height === 0) continue;
      const past = Math.max(b.bottom - r.bottom, r.top - b.top, b.right - r.right, r.left - b.left) / k;
      if (past > worst) { worst = past; what = e.tagName.toLowerCase(); }
      const hidden = Math.max(e.scrollHeight - e.clientHeight, e.scrollWidth - e.clientWidth);
      if (getComputedStyle(e).overflow !== 'visible' && e.clientHeight > 0 && hidden > 1 && hidden > worst) {
        worst = hidden; what = e.tagName.toLowerCase() + ', scrolled';
      }
    }
    const h = s.querySelector('h1, h2, h3');
    if (worst > 0.5) bad.push({slide: i + 1, heading: h ? h.textContent : '', px: Math.ceil(worst), element: what});
  });
  // Two unlike Chinese characters drawn in the slides' font: where no font has them, both are the same box.
  const family = getComputedStyle(document.querySelector('section')).fontFamily;
  const glyph = (ch) => {
    const c = document.createElement('canvas');
    c.width = c.height = 64;
    const g = c.getContext('2d');
    g.font = '48px ' + family;
    g.fillText(ch, 8, 52);
    return g.getImageData(0, 0, 64, 64).data.join();
  };
  const out = document.createElement('pre');
  out.id = 'cglab-fit';
  out.textContent = JSON.stringify({slides: bad, boxes: glyph('\u4e2d') === glyph('\u9f8d')});
  document.body.appendChild(out);
}));
)js";

struct Layout {
  std::vector<std::string> overflowing;  // "slide 3 (heading) by 41 px (img)"
  bool cjkBoxes = false;                 // Chinese characters are drawn as boxes
};

Layout layOut(const std::string& marp, const std::string& md, const fs::path& work) {
  const std::string html = (work / "fit-check.html").string();
  runMarp(marp, {"--html", "--template", "bare"}, md, html);
  std::string page = readText(html);
  const size_t body = page.rfind("</body>");
  if (body == std::string::npos) throw std::runtime_error(trf("marp wrote %s without </body>", html.c_str()));
  page.insert(body, std::string("<script>") + kFitScript + "</script>");
  std::ofstream(html, std::ios::binary) << page;
  const Finished chromium = runProcess({.argv = {kChromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                                                 "--window-size=1280,720", "--virtual-time-budget=20000", "--dump-dom",
                                                 "file://" + fs::absolute(html).string()},
                                        .stderrFile = "/dev/null",
                                        .captureStdout = true});
  const std::string& dom = chromium.out;
  static const std::regex result(R"re(<pre id="cglab-fit">([^<]*)</pre>)re");
  std::smatch m;
  fs::remove(html);
  if (!chromium.succeeded() || !std::regex_search(dom, m, result))
    throw std::runtime_error(trf("Chromium could not lay out %s to check that every slide fits", md.c_str()));
  std::string text = m[1].str();
  for (auto [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
    for (size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  const nlohmann::json j = nlohmann::json::parse(text);
  Layout layout;
  layout.cjkBoxes = j["boxes"].get<bool>();
  for (const auto& s : j["slides"])
    layout.overflowing.push_back(trf("slide %d (%s) by %d px (%s)", s["slide"].get<int>(),
                                     s["heading"].get<std::string>().c_str(), s["px"].get<int>(),
                                     s["element"].get<std::string>().c_str()));
  return layout;
}

}  // namespace

void requireDeckTools() {
  if (runProcess({.argv = {"fc-list", ":lang=zh", "family"}, .stderrFile = "/dev/null", .captureStdout = true})
          .out.find_first_not_of(" \n") == std::string::npos)
    throw InputError(tr("no font with Chinese glyphs is installed, so the deck's Chinese would be boxes; install one "
                        "(apt-get install fonts-noto-cjk)"));
  if (!fs::exists(kChromium))
    throw InputError(tr("the deck needs Chromium to check that every slide fits and to print the PDF; install it (apt-get "
                        "install chromium)"));
}

void buildDeck(const std::string& md, const std::string& html, const std::string& pdf) {
  if (!fs::exists(kChromium))
    throw InputError(tr("the deck needs Chromium to check that every slide fits and to print the PDF; install it (apt-get "
                        "install chromium)"));
  const std::string marp = marpCli();
  // the same Chromium lays out the check and prints the PDF: what fits here fits there
  const Layout layout = layOut(marp, md, fs::path(html).parent_path());
  if (layout.cjkBoxes)
    throw InputError(trf("%s: Chromium draws its Chinese as boxes (no font with CJK glyphs that it can use); install one "
                         "(apt-get install fonts-noto-cjk)",
                         md.c_str()));
  if (!layout.overflowing.empty()) {
    std::string list;
    for (const auto& b : layout.overflowing) list += (list.empty() ? "" : "; ") + b;
    throw InputError(trf("%s: %zu slides run past the slide: %s; split, shorten or shrink them in slides/chapter10.md",
                         md.c_str(), layout.overflowing.size(), list.c_str()));
  }
  runMarp(marp, {"--html"}, md, html);
  std::printf("%s\n", trf("wrote %s (every slide fits)", html.c_str()).c_str());
  runMarp(marp, {"--pdf", "--pdf-notes"}, md, pdf);
  std::printf("%s\n", trf("wrote %s (speaker notes as PDF notes)", pdf.c_str()).c_str());
}

int runSlides(const std::string& outDir, const std::string& site) {
  requireDeckTools();  // before minutes of benches
  const std::string manifest = CGLAB_SOURCE_DIR "/slides/figures.toml", deck = CGLAB_SOURCE_DIR "/slides/chapter10.md";
  std::vector<std::string> ids;
  const std::vector<FigureSpec> specs = readManifest(manifest);
  for (const auto& f : specs) ids.push_back(f.id);
  const std::string figures = outDir + "/figures", plots = outDir + "/plots", json = outDir + "/bench.json";
  resolveDeck(deck, figures, plots, ids, false);  // a bad reference fails before anything is rendered
  if (runExport(manifest, figures) != 0) return 2;
  for (const auto& f : specs) {  // a sequence is shown moving
    if (f.frames <= 0) continue;
    std::vector<Image> frames;
    for (int k = 0; k < f.frames; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, ".%04d.png", k);
      frames.push_back(readImage(figures + "/" + f.id + name));
    }
    writeAnimatedGif(figures + "/" + f.id + ".gif", frames, int(std::lround(1.0 / f.dt)));
    std::printf("%s\n", trf("wrote %s/%s.gif (%d frames)", figures.c_str(), f.id.c_str(), f.frames).c_str());
  }
  // The benchmarks: those that record the plots' series and every one the deck's notes name (`cglab bench
  // 10.3`), each in a child whose tables go to a log; here one line each. Their series merged into bench.json.
  std::vector<std::string> benches = bench::plottedBenches();
  static const std::regex named(R"(cglab bench ([0-9]+\.[0-9]+))");
  const std::string deckText = readText(deck);
  for (std::sregex_iterator it(deckText.begin(), deckText.end(), named), end; it != end; ++it)
    if (std::find(benches.begin(), benches.end(), (*it)[1].str()) == benches.end()) benches.push_back((*it)[1]);
  std::sort(benches.begin(), benches.end());
  fs::create_directories(outDir + "/bench");
  nlohmann::json series = nlohmann::json::object();
  for (size_t k = 0; k < benches.size(); ++k) {
    const std::string id = benches[k], log = outDir + "/bench/" + id + ".txt", part = outDir + "/bench/" + id + ".json";
    std::printf("%s", trf("[bench %zu/%zu] cglab bench %-6s ", k + 1, benches.size(), id.c_str()).c_str());
    std::fflush(stdout);
    const auto t0 = bench::Clock::now();
    if (!runProcess({.argv = {CGLAB_BUILD_DIR "/cglab", "bench", id, "-o", part}, .stdoutFile = log}).succeeded())
      throw std::runtime_error(trf("cglab bench %s failed; its output is in %s", id.c_str(), log.c_str()));
    std::printf("%s\n", trf("ok  %.0f s, tables in %s", bench::msSince(t0) / 1000, log.c_str()).c_str());
    std::fflush(stdout);  // before plots.py writes to the same output
    const nlohmann::json recorded = nlohmann::json::parse(readText(part));  // kept: items() only refers to it
    for (const auto& [key, value] : recorded.items()) series[key] = value;
  }
  writeTextAtomically(json, series.dump(1) + "\n");
  if (!runProcess({.argv = {"/usr/bin/python3", CGLAB_SOURCE_DIR "/slides/plots.py", json, plots}}).succeeded())
    throw InputError(tr("slides/plots.py failed; it needs Debian's python3-matplotlib (apt-get install python3-matplotlib)"));
  const fs::path md = fs::path(outDir) / "chapter10.md";
  std::map<std::string, std::string> live;  // each figure opens its step live in the browser's site (docs/web.md)
  for (const auto& f : specs) live[f.id] = site + figureAddress(f);
  writeTextAtomically(md.string(), resolveDeck(deck, figures, plots, ids, true, &series, live));
  buildDeck(md.string(), (fs::path(outDir) / "chapter10.html").string(), (fs::path(outDir) / "chapter10.pdf").string());
  return 0;
}

}  // namespace cglab
