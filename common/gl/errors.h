// GL errors in renders that write files: glGetError after each pass (cheap, unlike a debug context), so that
// a render the GL could not complete (out of memory, an invalid call) fails instead of writing its image.
#pragma once

#include <string>

namespace cglab::gl {

// Throws std::runtime_error naming every error glGetError holds and `what` the GL was doing (the CLI turns
// it into exit 1: an internal failure, not bad input); does nothing when there is none.
void throwOnGlError(const std::string& what);
// Empties glGetError's flags (before the first pass, so an older error is not blamed on it).
void clearGlErrors();

}  // namespace cglab::gl
