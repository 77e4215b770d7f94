// Fuzzes the figure manifest reader (slides/figures.toml's format, common/commands/figure.h): any text gives
// figures or InputErrors naming a line, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/commands/figure.h"
#include "common/params/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> errors;
  try {
    cglab::readManifestText(text, "fuzz.toml", &errors);
  } catch (const cglab::InputError&) {
  }
  return 0;
}
