// The `cglab` command line (docs/architecture.md). Exit status: 0 done, 2 bad input, 1 internal failure.
#pragma once

#include <string>
#include <vector>

#include "common/lesson/window.h"  // runWindow, `cglab run`

namespace cglab {

int runCli(const std::vector<std::string>& args);

// Subcommands implemented elsewhere in common/.
// The benchmarks named (all when none); their measured series into `seriesPath` when given, and with `json` on
// standard output instead of the tables.
int runBench(const std::vector<std::string>& steps, const std::string& seriesPath = "", bool json = false);  // bench/bench.cpp
int runExport(const std::string& manifest, const std::string& dir);  // commands/export.cpp

// Parses "WxH"; throws InputError naming the option.
void parseSize(const std::string& text, int& w, int& h);

}  // namespace cglab
