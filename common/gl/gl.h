// The one include for OpenGL: the glad 2 loader generated at build time, GL 4.1 core and OpenGL ES 3.0 merged
// (CMakeLists.txt): every call CG Lab makes exists in both, or is an extension asked of the context first.
#pragma once
#include <glad/gl.h>
