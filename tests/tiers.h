// The environment that makes each GL tier for a child process (`VAR=value ...`, for a shell), Mesa standing in
// for the tiers we cannot have here; tests/CMakeLists.txt defines them once, for these and for its tier runs.
#pragma once

#include <map>
#include <string>

namespace cglab::test {

inline const std::map<std::string, std::string>& tierEnvironment() {
  static const std::map<std::string, std::string> env = {
      {"4.5", ""}, {"4.1", CGLAB_TIER_ENV_GL41}, {"es3.0", CGLAB_TIER_ENV_ES30}};
  return env;
}

}  // namespace cglab::test
