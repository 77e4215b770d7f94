// libFuzzer target: any bytes as a Wavefront OBJ file (common/scene/obj.cpp).
#include "tests/fuzz/mesh_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzzMeshFile(data, size, ".obj"); }
