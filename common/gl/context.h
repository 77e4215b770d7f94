// What every OpenGL context of CG Lab shares: the window's (common/gl/glfw_context.h) and the headless one of
// the commands (common/commands/headless_context.h) make the best GL tier's context (common/gl/tier.h), load the
// same entry points through glad, and draw into a framework-owned Framebuffer.
#pragma once

#include <string>

namespace cglab::gl {

// Whether a debug context is asked for: CGLAB_GL_DEBUG=1 (`--debug`; the tests set it). Only then are GL
// errors reported through KHR_debug: a debug context with synchronous output costs about 1 ms a frame.
bool debugRequested();

// "renderer string (GL version)" of the current context, for metadata and bench tables.
std::string rendererString();

// Routes KHR_debug messages of the current context: errors are counted and kept for tests.
void installDebugOutput();
int debugErrorCount();
std::string lastDebugError();

}  // namespace cglab::gl
