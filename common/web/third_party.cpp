// The implementations that the native build links from Debian's shared libraries (libtinyobjloader,
// libtinygltf with the stb_image it is built with, libstb, which Dear ImGui's package uses for its font atlas),
// compiled into the browser build from the same Debian headers: the same parsers and the same glyph rasteriser.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_EXTERNAL_IMAGE  // CG Lab reads no image through tinygltf (common/scene/gltf.cpp)
#include <tiny_gltf.h>              // includes <stb_image.h> and <stb_image_write.h>: cmake/web.cmake

#define STB_RECT_PACK_IMPLEMENTATION
#include <stb/stb_rect_pack.h>
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>
