#include "common/scene/gltf_schema.h"

#include <set>

#include "common/i18n/text.h"

namespace cglab {

namespace {

using nlohmann::json;

enum class Kind { String, Index, Number, NumberOrArray, Object, Array, ExtensionMap };

// Properties by name, with the type the schema gives them wherever they appear. `scale` is a number in a
// normal texture info and an array in a node; `target` differs between buffer views and animations (skipped).
Kind kindOf(const std::string& key, bool& known) {
  static const std::set<std::string> strings = {"name", "uri", "mimeType", "generator", "version", "minVersion",
                                                "copyright", "alphaMode", "interpolation", "path"};
  static const std::set<std::string> indices = {"scene", "index", "mesh", "skin", "camera", "material", "indices",
                                                "bufferView", "buffer", "source", "sampler", "texCoord", "count",
                                                "byteOffset", "byteLength", "byteStride", "componentType", "mode",
                                                "node", "input", "output", "skeleton", "inverseBindMatrices",
                                                "magFilter", "minFilter", "wrapS", "wrapT"};
  static const std::set<std::string> numbers = {"strength", "metallicFactor", "roughnessFactor", "alphaCutoff"};
  static const std::set<std::string> objects = {"asset", "pbrMetallicRoughness", "normalTexture", "occlusionTexture",
                                                "emissiveTexture", "baseColorTexture", "metallicRoughnessTexture",
                                                "attributes", "sparse", "values"};
  static const std::set<std::string> arrays = {
      "accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials", "meshes", "nodes",
      "samplers", "scenes", "skins", "textures", "primitives", "children", "matrix", "translation", "rotation",
      "weights", "targets", "joints", "channels", "extensionsUsed", "extensionsRequired", "min", "max",
      "baseColorFactor", "emissiveFactor"};
  known = true;
  if (strings.count(key)) return Kind::String;
  if (indices.count(key)) return Kind::Index;
  if (numbers.count(key)) return Kind::Number;
  if (key == "scale") return Kind::NumberOrArray;
  if (objects.count(key)) return Kind::Object;
  if (arrays.count(key)) return Kind::Array;
  if (key == "extensions") return Kind::ExtensionMap;
  known = false;
  return Kind::Object;
}

bool hasKind(const json& v, Kind k) {
  switch (k) {
    case Kind::String: return v.is_string();
    case Kind::Index: return v.is_number_integer() && v.get<long long>() >= 0;
    case Kind::Number: return v.is_number();
    case Kind::NumberOrArray: return v.is_number() || v.is_array();
    case Kind::Object: return v.is_object();
    case Kind::Array: return v.is_array();
    case Kind::ExtensionMap:
      if (!v.is_object()) return false;
      for (const auto& [name, ext] : v.items())
        if (!ext.is_object()) return false;
      return true;
  }
  return false;
}

const char* describe(Kind k) {
  switch (k) {
    case Kind::String: return "a string";
    case Kind::Index: return "a non-negative integer";
    case Kind::Number: return "a number";
    case Kind::NumberOrArray: return "a number or an array";
    case Kind::Object: return "an object";
    case Kind::Array: return "an array";
    case Kind::ExtensionMap: return "an object of extension objects";
  }
  return "";
}

// Files nest a few levels (a texture info in a material in the list); far deeper is no glTF.
constexpr int kMaxDepth = 32;

std::string check(const json& v, const std::string& where, int depth) {
  if (depth > kMaxDepth) return trf("%s nests deeper than %d levels", where.c_str(), kMaxDepth);
  if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i)
      if (std::string e = check(v[i], where + "[" + std::to_string(i) + "]", depth + 1); !e.empty()) return e;
  } else if (v.is_object()) {
    for (const auto& [key, value] : v.items()) {
      if (key == "extras") continue;  // anything goes there, and extensions have schemas of their own
      const std::string at = where.empty() ? key : where + "." + key;
      bool known = false;
      const Kind kind = kindOf(key, known);
      if (known && !hasKind(value, kind)) {
        std::string text = value.dump();
        if (text.size() > 40) text = text.substr(0, 37) + "...";
        return trf("%s must be %s, not %s", at.c_str(), tr(describe(kind)).c_str(), text.c_str());
      }
      if (key == "extensions") continue;
      if (std::string e = check(value, at, depth + 1); !e.empty()) return e;
    }
  }
  return "";
}

}  // namespace

std::string gltfTypeError(const json& doc) {
  if (!doc.is_object()) return tr("the document must be a JSON object");
  return check(doc, "", 0);
}

}  // namespace cglab
