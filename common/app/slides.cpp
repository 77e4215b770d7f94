#include "common/app/slides.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/app/cli.h"
#include "common/app/figure.h"
#include "common/measure/bench.h"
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
    body += line + "\n";
    done = !last.empty() && line.find(last) != std::string::npos;
  }
  if (body.empty() || (!last.empty() && !done))
    throw InputError(at + ": " + file.string() + " has no lines from \"" + first + "\" to \"" + last + "\"; fix the anchors");
  const std::string lang = file.extension() == ".cpp" || file.extension() == ".h" ? "cpp" : "glsl";
  return "```" + lang + "\n" + body + "```\n";
}

}  // namespace

std::string resolveDeck(const std::string& deckPath, const std::string& figureDir, const std::string& plotDir,
                        const std::vector<std::string>& figureIds, bool inlineFigures) {
  static const std::regex code(R"re(^<!--\s*code:\s*(\S+)(?:\s+"([^"]*)"\s+"([^"]*)")?\s*-->\s*$)re");
  static const std::regex figure(R"(!\[([^\]]*)\]\((figure|plot):([^)\s]+)\))");
  const std::string plotScript = readText(CGLAB_SOURCE_DIR "/slides/plots.py");
  if (!fs::exists(deckPath)) throw InputError("deck '" + deckPath + "' does not exist");
  std::istringstream in(readText(deckPath));
  std::string line, out;
  int n = 0;
  while (std::getline(in, line)) {
    const std::string at = deckPath + ":" + std::to_string(++n);
    std::smatch m;
    if (std::regex_match(line, m, code)) {
      const fs::path file = fs::path(CGLAB_SOURCE_DIR) / m[1].str();
      if (!fs::is_regular_file(file)) throw InputError(at + ": code file " + m[1].str() + " does not exist");
      out += codeBlock(file, m[2].str(), m[3].str(), at);
      continue;
    }
    std::string resolved;
    auto begin = line.cbegin();
    for (std::sregex_iterator it(line.begin(), line.end(), figure), end; it != end; ++it) {
      const bool isPlot = (*it)[2] == "plot";
      const std::string id = (*it)[3];
      if (!isPlot && std::find(figureIds.begin(), figureIds.end(), id) == figureIds.end())
        throw InputError(at + ": figure '" + id + "' is not in slides/figures.toml; add it there or fix the id");
      if (isPlot && plotScript.find("\"" + id + "\"") == std::string::npos)
        throw InputError(at + ": plot '" + id + "' is not one slides/plots.py draws; add it to PLOTS or fix the key");
      const fs::path png = fs::path(isPlot ? plotDir : figureDir) / (id + ".png");
      if (inlineFigures && !fs::exists(png))
        throw InputError(at + ": " + (isPlot ? "plot '" : "figure '") + id + "' was not made in " + png.parent_path().string());
      const std::string src = inlineFigures ? "data:image/png;base64," + base64(readText(png)) : png.string();
      resolved += std::string(begin, (*it)[0].first) + "![" + (*it)[1].str() + "](" + src + ")";
      begin = (*it)[0].second;
    }
    out += resolved + std::string(begin, line.cend()) + "\n";
  }
  return out;
}

int runSlides(const std::string& outDir) {
  const std::string manifest = CGLAB_SOURCE_DIR "/slides/figures.toml", deck = CGLAB_SOURCE_DIR "/slides/chapter10.md";
  std::vector<std::string> ids;
  for (const auto& f : readManifest(manifest)) ids.push_back(f.id);
  const std::string figures = outDir + "/figures", plots = outDir + "/plots", json = outDir + "/bench.json";
  resolveDeck(deck, figures, plots, ids, false);  // a bad reference fails before anything is rendered
  if (runExport(manifest, figures) != 0) return 2;
  // the measured figures: the benchmarks' series, drawn by Debian's matplotlib
  if (runBench(bench::plottedBenches(), json) != 0) return 1;
  if (std::system(("/usr/bin/python3 '" CGLAB_SOURCE_DIR "/slides/plots.py' '" + json + "' '" + plots + "'").c_str()) != 0)
    throw InputError("slides/plots.py failed; it needs Debian's python3-matplotlib (apt-get install python3-matplotlib)");
  const fs::path md = fs::path(outDir) / "chapter10.md";
  std::ofstream(md) << resolveDeck(deck, figures, plots, ids, true);
  // Marp CLI: pinned, installed once into the build tree (npm registry), never committed
  const std::string tools = CGLAB_BUILD_DIR "/slides-tools", marp = tools + "/node_modules/.bin/marp";
  if (!fs::exists(marp) &&
      std::system(("npm install --silent --no-audit --no-fund --prefix '" + tools + "' @marp-team/marp-cli@4.5.1 >&2").c_str()) != 0)
    throw InputError("Marp CLI could not be installed with npm (@marp-team/marp-cli@4.5.1); install npm (apt-get install npm) and check access to its registry");
  const std::string html = (fs::path(outDir) / "chapter10.html").string();
  if (std::system(("'" + marp + "' --html --no-stdin '" + md.string() + "' -o '" + html + ".tmp.html' >&2 && mv '" +
                   html + ".tmp.html' '" + html + "'").c_str()) != 0)
    throw std::runtime_error("marp failed building " + html);
  std::printf("wrote %s\n", html.c_str());
  const char* chromium = "/usr/bin/chromium";
  if (fs::exists(chromium)) {
    const std::string pdf = (fs::path(outDir) / "chapter10.pdf").string();
    if (std::system(("CHROME_PATH=" + std::string(chromium) + " '" + marp + "' --pdf --no-stdin '" + md.string() +
                     "' -o '" + pdf + ".tmp.pdf' >&2 && mv '" + pdf + ".tmp.pdf' '" + pdf + "'").c_str()) == 0)
      std::printf("wrote %s\n", pdf.c_str());
  } else {
    std::printf("no PDF: Chromium is not installed (apt-get install chromium)\n");
  }
  return 0;
}

}  // namespace cglab
