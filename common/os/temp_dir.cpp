#include "common/os/temp_dir.h"

#include <cstdlib>
#include <stdexcept>

namespace cglab {

namespace fs = std::filesystem;

fs::path makeTempDir(const std::string& prefix) {
  std::string t = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(t.data())) throw std::runtime_error("cannot create a folder under " + fs::temp_directory_path().string());
  return t;
}

}  // namespace cglab
