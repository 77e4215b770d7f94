// The fuzz build compiles Debian's tinyobjloader and tinygltf headers itself, so that the sanitizers and
// libFuzzer's coverage see inside them (the main build links their shared libraries). Images are never
// decoded (gltf.cpp installs its own image callback), so tinygltf is built without stb_image
// (TINYGLTF_NO_STB_IMAGE and _WRITE, defined for the whole target in CMakeLists.txt).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
