// GLFW's side of the contexts (common/gl/context.h): the window's, and the hidden one headless work draws
// into where there is no EGL.
#pragma once

#include <string>

struct GLFWwindow;

namespace cglab::gl {

// A GLFW window (shown or hidden) with the context of the first tier of tiersToTry() GLFW makes, current, its
// entry points loaded and its capabilities read (loadContext). No stencil: the scene is drawn into the back
// buffer, and a packed depth-stencil buffer cost 10.1's frame 8.0 ms against 5.5-6.5 without (llvmpipe clears
// and tests depth in D24S8 around the stencil bits). nullptr when no tier's context is made, `tried` naming
// them. glfwInit() must have succeeded.
GLFWwindow* openContextWindow(int width, int height, const char* title, bool visible, bool debug, std::string& tried);

// How many times larger than at 96 dpi text should be drawn in `window` (1 on most screens, 2 on a Retina
// display or under Xft.dpi: 192, 1.5 at Windows' 150 %): GLFW's content scale, and in the browser the page's
// device pixel ratio (which a page zoom changes too).
float contentScale(GLFWwindow* window);

}  // namespace cglab::gl
