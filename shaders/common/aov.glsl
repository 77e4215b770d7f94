// AOV capture: the second colour output carries the quantity named by `aov` (AOV_NORMAL, ... defined
// by the framework from the command-line contract), A = 1 marking coverage. aov = 0 in the shaded pass.
layout(location = 1) out vec4 aovColor;
uniform int aov;

void aovWrite(int id, vec3 value)
{
    if (aov == id) aovColor = vec4(value, 1.0);
}
