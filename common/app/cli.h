// The `cglab` command line (design.md §3). Exit status: 0 done, 2 bad input, 1 internal failure.
#pragma once

#include <string>
#include <vector>

namespace cglab {

int runCli(const std::vector<std::string>& args);

// Subcommands implemented elsewhere in common/.
int runWindow(const std::string& step, const std::vector<std::string>& sets, int frames,
              const std::string& screenshot);  // app/window.cpp; step "" = the launcher
int runBench(const std::vector<std::string>& steps, const std::string& jsonPath = "");  // measure/bench.cpp
int runExport(const std::string& manifest, const std::string& dir);  // app/export.cpp

// Parses "WxH"; throws InputError naming the option.
void parseSize(const std::string& text, int& w, int& h);

}  // namespace cglab
