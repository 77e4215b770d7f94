#include "common/os/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/i18n/text.h"
#include "common/params/params.h"

namespace cglab {

namespace fs = std::filesystem;

void writeAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  const fs::path target(path);
  if (target.has_parent_path() && !fs::is_directory(target.parent_path()))
    throw InputError(trf("cannot write '%s': folder '%s' does not exist; create it first", path.c_str(),
                         target.parent_path().string().c_str()));
  const fs::path tmp = target.parent_path() / ("." + target.stem().string() + ".tmp" + std::to_string(getpid()) +
                                               target.extension().string());
  try {
    write(tmp.string());
    fs::rename(tmp, target);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();  // the last buffer is written here: a full disk fails here, not before
    if (!out) throw std::runtime_error(trf("cannot write %s: %s (disk full?)", path.c_str(), std::strerror(errno)));
  });
}

}  // namespace cglab
