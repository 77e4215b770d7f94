// Fuzzes the assignment reader (assignments/<id>/assignment.toml, common/grade/assignment.h): any text gives
// an assignment or an InputError naming the file and line, nothing else. The text is written to a file in a
// folder of this process (the reader takes a folder: the assignment's id is its name).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/grade/assignment.h"
#include "common/params/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("cglab-fuzz-assignment-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  std::ofstream(dir / "assignment.toml", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  try {
    cglab::grade::loadAssignment(dir.string());
  } catch (const cglab::InputError&) {
  }
  return 0;
}
