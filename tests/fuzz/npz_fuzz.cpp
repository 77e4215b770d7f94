// Fuzzes the .npz reader (common/image/npz.h): any bytes give arrays or an InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/image/npz.h"
#include "common/params/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    cglab::parseNpz(bytes, "fuzz.npz");
  } catch (const cglab::InputError&) {
  }
  try {
    cglab::parseNpy(bytes, "fuzz.npy");
  } catch (const cglab::InputError&) {
  }
  return 0;
}
