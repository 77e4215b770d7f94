// The parsing every `cglab` command shares (CLI11): `cglab CMD --help` (or -h) prints the command's options
// and their meaning, and any parse error is an InputError of one line that names the option and points to
// the command's --help (exit 2, docs/architecture.md).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace cglab {

// A command's parser, named as the user types it ("cglab render"). An option given twice keeps the last value;
// an unknown option, or a word no positional takes, is reported by parseCommand, naming it.
void describeCommand(CLI::App& app);

// Parses `args` (what follows the command's name). Returns false when --help was asked for and has been
// printed (the command then exits 0).
bool parseCommand(CLI::App& app, const std::vector<std::string>& args);

// The --json flag of every command that offers it.
void addJsonFlag(CLI::App& app, bool& json);

}  // namespace cglab
