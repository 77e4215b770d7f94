// libFuzzer target: any bytes as a glTF 2.0 file (common/scene/gltf.cpp), binary where they start with the
// .glb magic "glTF", else JSON.
#include <cstring>

#include "tests/fuzz/mesh_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzzMeshFile(data, size, size >= 4 && std::memcmp(data, "glTF", 4) == 0 ? ".glb" : ".gltf");
}
