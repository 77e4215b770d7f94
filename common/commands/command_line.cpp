#include "common/commands/command_line.h"

#include <cstdio>

#include "common/params/params.h"

namespace cglab {

void describeCommand(CLI::App& app) {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.allow_extras();  // unknown options come back from parse, to be named in our words
  app.footer("Any command takes --lang zh|en: the language of the panel, its notes and messages (default: the locale's).");
}

void addJsonFlag(CLI::App& app, bool& json) { app.add_flag("--json", json, "print JSON on stdout instead of the text table"); }

bool parseCommand(CLI::App& app, const std::vector<std::string>& args) {
  const std::string help = "see " + app.get_name() + " --help";
  const std::string command = app.get_name().substr(app.get_name().find(' ') + 1);  // "render" of "cglab render"
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes the arguments last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return false;
  } catch (const CLI::ArgumentMismatch& e) {
    // "--set: 1 required NAME=VALUE missing": the option came last, without its value
    const std::string what = e.what();
    if (what.ends_with(" missing")) throw InputError(what.substr(0, what.find(':')) + " needs a value; " + help);
    throw InputError(command + ": " + what + "; " + help);
  } catch (const CLI::ParseError& e) {
    throw InputError(command + ": " + e.what() + "; " + help);
  }
  for (const std::string& extra : app.remaining(true))
    if (extra.size() > 1 && extra[0] == '-') throw InputError(command + ": unknown option '" + extra + "'; " + help);
  if (!app.remaining(true).empty()) throw InputError(command + ": unexpected '" + app.remaining(true).front() + "'; " + help);
  return true;
}

}  // namespace cglab
