#include "common/os/temp_dir.h"

#include <cstdlib>
#include <stdexcept>

#include "common/i18n/text.h"

namespace cglab {

namespace fs = std::filesystem;

fs::path makeTempDir(const std::string& prefix) {
  std::string t = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(t.data()))
    throw std::runtime_error(trf("cannot create a folder under %s", fs::temp_directory_path().string().c_str()));
  return t;
}

}  // namespace cglab
