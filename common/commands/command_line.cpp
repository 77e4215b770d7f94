#include "common/commands/command_line.h"

#include <cstdio>

#include "common/i18n/text.h"
#include "common/params/params.h"

namespace cglab {

void describeCommand(CLI::App& app) {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.allow_extras();  // unknown options come back from parse, to be named in our words
  app.footer("Any command takes --lang zh|en: the language of the panel, its notes and messages (default: the locale's).");
}

void addJsonFlag(CLI::App& app, bool& json) { app.add_flag("--json", json, "print JSON on stdout instead of the text table"); }

bool parseCommand(CLI::App& app, const std::vector<std::string>& args) {
  const std::string& name = app.get_name();  // "cglab render": each message ends "; see cglab render --help"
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
    if (what.ends_with(" missing"))
      throw InputError(trf("%s needs a value; see %s --help", what.substr(0, what.find(':')).c_str(), name.c_str()));
    throw InputError(trf("%s: %s; see %s --help", command.c_str(), what.c_str(), name.c_str()));
  } catch (const CLI::ParseError& e) {
    throw InputError(trf("%s: %s; see %s --help", command.c_str(), e.what(), name.c_str()));
  }
  for (const std::string& extra : app.remaining(true))
    if (extra.size() > 1 && extra[0] == '-')
      throw InputError(trf("%s: unknown option '%s'; see %s --help", command.c_str(), extra.c_str(), name.c_str()));
  if (!app.remaining(true).empty())
    throw InputError(trf("%s: unexpected '%s'; see %s --help", command.c_str(), app.remaining(true).front().c_str(),
                         name.c_str()));
  return true;
}

}  // namespace cglab
