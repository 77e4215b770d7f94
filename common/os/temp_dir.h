// A fresh folder of this process's own under the system's temporary folder (mkdtemp).
#pragma once

#include <filesystem>
#include <string>

namespace cglab {

// PREFIX-XXXXXX under the temporary folder; throws when it cannot be made. The caller removes it.
std::filesystem::path makeTempDir(const std::string& prefix);

}  // namespace cglab
