// The one include for OpenGL: the glad 2 loader generated at build time (GL 4.5 core).
#pragma once
#include <glad/gl.h>
