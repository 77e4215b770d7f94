// `cglab web`: the browser's site (docs/web.md). The lesson runtime and the steps compiled once more by
// Debian's Emscripten (cmake/web.cmake), the page (common/web/index.html), and one package of what the runtime
// reads (the shaders, the asset manifest, the assets and the generated assets, baked here by the native build),
// written as a static folder that any web server can serve.
#pragma once

#include <string>
#include <vector>

namespace cglab {

// Builds the browser's program (incrementally, in the build tree's web/) and writes the site into `folder`,
// replacing a site there (never another folder). Prints what it wrote. Throws InputError for a folder that is
// not a site, or a missing Emscripten; std::runtime_error when the build fails.
void buildSite(const std::string& folder);
// A site folder's files and their sizes in bytes, largest first
std::vector<std::pair<std::string, long long>> siteFiles(const std::string& folder);

// args: what follows `web` on the command line: [-o DIR] [--serve [--port N]]
int runWebCmd(const std::vector<std::string>& args);

}  // namespace cglab
