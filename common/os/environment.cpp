#include "common/os/environment.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace cglab {

namespace fs = std::filesystem;

std::string findExecutable(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
  return "";
}

void setEnvironment(const std::string& name, const std::string& value) { setenv(name.c_str(), value.c_str(), 1); }
void unsetEnvironment(const std::string& name) { unsetenv(name.c_str()); }
long processId() { return long(getpid()); }


}  // namespace cglab
