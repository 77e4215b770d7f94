#include "common/gl/tier.h"

#include <cstdlib>

#include "common/gl/gl.h"
#include "common/i18n/text.h"
#include "common/os/environment.h"
#include "common/params/params.h"

namespace cglab::gl {

namespace {
Capabilities g_caps;
bool g_made = false;  // loadContext ran: a context exists

struct Named {
  Tier tier;
  const char *name, *option;
};
constexpr Named kTiers[] = {{Tier::Gl45, "GL 4.5 core", "4.5"}, {Tier::Gl41, "GL 4.1 core", "4.1"}, {Tier::Es30, "OpenGL ES 3.0", "es3.0"}};
const Named& named(Tier t) { return kTiers[int(t)]; }  // kTiers in the enum's order
}  // namespace

const char* tierName(Tier t) { return named(t).name; }
const char* tierOption(Tier t) { return named(t).option; }

std::optional<Tier> tierOfOption(const std::string& option) {
  for (const Named& n : kTiers)
    if (option == n.option) return n.tier;
  return std::nullopt;
}

std::optional<Tier> requestedTier() {
  const char* v = std::getenv("CGLAB_GL");
  return v ? tierOfOption(v) : std::nullopt;
}

void requestTier(std::optional<Tier> t) {
  if (t) setEnvironment("CGLAB_GL", tierOption(*t));
  else unsetEnvironment("CGLAB_GL");
}

std::vector<Tier> tiersToTry() {
  if (const auto t = requestedTier()) return {*t};
  return {Tier::Gl45, Tier::Gl41, Tier::Es30};
}

ContextVersion contextVersion(Tier t) {
  switch (t) {
    case Tier::Gl45: return {4, 5, false};
    case Tier::Gl41: return {4, 1, false};
    case Tier::Es30: return {3, 0, true};
  }
  return {4, 5, false};
}

bool loadContext(Tier t, GetProc getProc) {
  const auto load = reinterpret_cast<GLADloadfunc>(getProc);
  if (!(t == Tier::Es30 ? gladLoadGLES2(load) : gladLoadGL(load))) return false;
  Capabilities c;
  c.tier = t;
  c.es = t == Tier::Es30;
  // storage buffers, their barrier and binding qualifiers are GL 4.3 / GLSL 4.20-4.30: the 4.5 tier's alone
  // (a 4.1 context has no glGetProgramResourceIndex to bind a block without the qualifier)
  c.storageBuffers = t == Tier::Gl45 && GLAD_GL_ARB_shader_storage_buffer_object && GLAD_GL_ARB_shader_image_load_store;
  c.debugOutput = GLAD_GL_KHR_debug;
  c.tessellation = c.geometryShaders = c.textureQueryLod = !c.es;
  c.textureQueryLevels = c.bindingQualifiers = c.earlyFragmentTests = t == Tier::Gl45;
  c.floatColorTargets = !c.es || GLAD_GL_EXT_color_buffer_float;
  c.floatTextureFiltering = !c.es || GLAD_GL_OES_texture_float_linear;
  g_caps = c;
  g_made = true;
  return true;
}

const Capabilities& capabilities() { return g_caps; }

namespace {
// params' CapabilityCheck: on the context made, or before one on the tier asked for; "" where not known yet
std::string missingCapability(const std::string& capability) {
  const std::optional<Tier> t = g_made ? std::optional<Tier>(g_caps.tier) : requestedTier();
  if (!t) return "";
  const bool es = *t == Tier::Es30;  // what the tiers lack for good, context or not
  if (capability == "tessellation" && es) return trf("%s has no tessellation shaders", tierName(*t));
  if (capability == "geometry_shaders" && es) return trf("%s has no geometry shaders", tierName(*t));
  return "";
}
[[maybe_unused]] const bool kCapabilityCheck = (setCapabilityCheck(&missingCapability), true);
}  // namespace

std::string shaderHeader() {
  const Capabilities& c = g_caps;
  std::string h = c.tier == Tier::Gl45 ? "#version 450 core\n" : c.tier == Tier::Gl41 ? "#version 410 core\n"
                                                                                       : "#version 300 es\n"
                                                                                         "precision highp float;\n"
                                                                                         "precision highp int;\n"
                                                                                         "precision highp sampler2D;\n";
  auto define = [&](const char* name, bool on) { h += std::string("#define CGLAB_") + name + (on ? " 1\n" : " 0\n"); };
  define("ES", c.es);
  define("STORAGE_BUFFERS", c.storageBuffers);
  define("TEXTURE_QUERY_LOD", c.textureQueryLod);
  define("TEXTURE_QUERY_LEVELS", c.textureQueryLevels);
  define("EARLY_FRAGMENT_TESTS", c.earlyFragmentTests);
  return h;
}

}  // namespace cglab::gl
