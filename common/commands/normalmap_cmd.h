// `cglab normalmap`: a tangent-space normal map from a height map (common/image/normalmap.h does the maths).
#pragma once

#include <string>
#include <vector>

namespace cglab {

// args: what follows `normalmap` on the command line. Returns 0 when N.png is written (or --help printed);
// throws InputError, leaving no file, on bad input.
int runNormalmapCmd(const std::vector<std::string>& args);

}  // namespace cglab
