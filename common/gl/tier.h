// The OpenGL tiers CG Lab runs on (docs/architecture.md, "GL tiers"): GL 4.5 core (Linux, Windows), GL 4.1
// core (macOS stops there) and OpenGL ES 3.0 (WebGL2 is ES 3.0). One set of GL calls and one set of shaders
// serves all three: the C++ side calls what GL 4.1 core and ES 3.0 both have (the loader holds nothing else),
// plus what the context reports (Capabilities); every shader gets its #version and a define per capability
// from shaderHeader(), never a second copy.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cglab::gl {

enum class Tier { Gl45, Gl41, Es30 };

const char* tierName(Tier t);    // "GL 4.5 core", "GL 4.1 core", "OpenGL ES 3.0"
const char* tierOption(Tier t);  // --gl's word for it: "4.5", "4.1", "es3.0"
std::optional<Tier> tierOfOption(const std::string& option);  // nullopt for a word that names none

// The tier asked for (`--gl`), kept in the environment (CGLAB_GL) so that child processes, the grader's
// renders, draw on it too; nullopt (auto): the best the machine has.
std::optional<Tier> requestedTier();
void requestTier(std::optional<Tier> t);
// The tiers a context is made for, in turn until one is made: the requested one, or all, best first.
std::vector<Tier> tiersToTry();

// What the current context can do: its tier's own, and what the context reports beyond it.
struct Capabilities {
  Tier tier = Tier::Gl45;
  bool es = false;
  bool storageBuffers = false;     // GL 4.3 or ARB_shader_storage_buffer_object (never in GLSL ES 3.00)
  bool debugOutput = false;        // KHR_debug
  bool tessellation = false;       // GL 4.0; no ES 3.0
  bool geometryShaders = false;    // GL 3.2; no ES 3.0
  bool textureQueryLod = false;    // GLSL 4.00 textureQueryLod; no ES 3.0
  bool textureQueryLevels = false; // GLSL 4.30 textureQueryLevels
  bool bindingQualifiers = false;  // GLSL 4.20 layout(binding = N); else the loader binds samplers by uniform
  bool earlyFragmentTests = false; // GLSL 4.20 layout(early_fragment_tests)
  bool floatColorTargets = false;  // RGBA32F colour buffers: desktop GL, EXT_color_buffer_float on ES
  bool floatTextureFiltering = false;  // linear filtering of RGBA32F textures: desktop GL, OES_texture_float_linear on ES
};
// The context a tier asks EGL or GLFW for: OpenGL 4.5 or 4.1 core, or OpenGL ES 3.0.
struct ContextVersion {
  int major, minor;
  bool es;
};
ContextVersion contextVersion(Tier t);
// A function from an entry point's name to the entry point: eglGetProcAddress, glfwGetProcAddress.
using GetProc = void (*(*)(const char*))();
// With the tier's context current: loads its entry points (glad's GL or GLES2 loader) and reads what it can
// do (capabilities()). False when the entry points did not load.
bool loadContext(Tier t, GetProc getProc);
const Capabilities& capabilities();

// The lines that begin every shader on the current tier: the #version line, ES's default precisions, and
// CGLAB_<CAPABILITY> 0|1 for each capability above that a shader may test.
std::string shaderHeader();

}  // namespace cglab::gl
