// `cglab tangents FILE [--json]`: the tangent frame generateTangents gives every face corner of an OBJ or glTF mesh.
#pragma once

#include <string>
#include <vector>

namespace cglab {

// `args` follow the subcommand. Prints, face by face and corner by corner in file order, the corner's
// position, normal, uv and tangent (xyz, w) as a table, or with --json as an array of objects
// {"face", "corner", "position", "normal", "uv", "tangent"}. Throws InputError for bad arguments or meshes.
int runTangentsCmd(const std::vector<std::string>& args);

}  // namespace cglab
