// AOV capture: the second colour output carries the quantity named by `aov` (AOV_NORMAL, ... defined
// by the framework from the command-line contract), A = 1 marking coverage. AOV_PASS is a #define: in a
// shaded frame (AOV_PASS 0) aovWrite is empty, so the varyings that only AOVs read are dropped by the
// linker and never interpolated (10.5's terrain, 276k triangles of ~2 px: 8 inputs took 29 ms a frame on
// llvmpipe where 4 took 13, docs/architecture.md "Speed").
#if AOV_PASS
layout(location = 1) out vec4 aovColor;
uniform int aov;

void aovWrite(int id, vec3 value)
{
    if (aov == id) aovColor = vec4(value, 1.0);
}
#else
void aovWrite(int id, vec3 value) {}
#endif
