// The part of the glTF 2.0 JSON schema that tinygltf does not enforce: the types of the properties.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace cglab {

// "" when every property of `doc` that the glTF 2.0 schema types has that type (names and uris strings,
// indices non-negative integers, factors numbers, texture infos and extensions objects, lists arrays),
// else what is wrong where, e.g. "materials[0].name must be a string, not 42".
std::string gltfTypeError(const nlohmann::json& doc);

}  // namespace cglab
