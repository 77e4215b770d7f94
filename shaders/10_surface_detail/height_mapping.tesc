#version 430
// Step 10.5, tessellation variant (the bridge to chapter 12): each mesh triangle is a patch. An edge is
// split into as many segments as it spans texels, spaced as far apart as the height error allows at its
// distance (tess_error.glsl), and no more than the pixels it covers; the inside gets about as many
// vertices as the patch covers texels at that spacing (a triangle at inner level n holds ~3n²/4) and no
// more than its pixels. An edge's level depends on its two end points only, so both patches that share
// it split it alike.
layout (vertices = 3) out;
in vec2 vertUv[];
out vec2 patchUv[];

#include "common/safe.glsl"
#include "10_surface_detail/height_surface.glsl"
uniform mat4 mv_matrix;
uniform mat4 proj_matrix;
#include "10_surface_detail/tess_error.glsl"
uniform vec2 viewport;    // pixels
uniform vec2 mapTexels;   // texels per unit of u and v
uniform int max_tess_level;

vec3 eye[3];       // the displaced corners in camera space
vec2 screen[3];    // and in pixels
bool behind;       // a corner lies behind the camera: no pixel measure

float level(float n)
{
    return clamp(ceil(n), 1.0, float(min(max_tess_level, gl_MaxTessGenLevel)));
}

float edgeLevel(int a, int b)
{
    float texels = length((vertUv[b] - vertUv[a]) * mapTexels);
    float pixels = behind ? 3.0e38 : length(screen[b] - screen[a]);
    return level(min(texels / allowedSpacing(length(0.5 * (eye[a] + eye[b]))), pixels));
}

float area(vec2 a, vec2 b, vec2 c)
{
    return 0.5 * abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

void main(void)
{   patchUv[gl_InvocationID] = vertUv[gl_InvocationID];
    if (gl_InvocationID != 0) return;
    behind = false;
    for (int k = 0; k < 3; ++k) {
        Surface S = surfaceAt(vertUv[k]);
        // HIDDEN(displace) begin
        vec4 e = mv_matrix * vec4(S.P + S.N * (heightAt(vertUv[k], 0.0) * height_scale), 1.0);
        // kit: vec4 e = mv_matrix * vec4(S.P, 1.0);   // the reference: the displaced corner, as TODO(displace)
        // HIDDEN(displace) end
        vec4 clip = proj_matrix * e;
        eye[k] = e.xyz;
        behind = behind || clip.w <= 0.0;
        screen[k] = clip.xy / clip.w * 0.5 * viewport;
    }
    // outer level k belongs to the edge opposite vertex k
    gl_TessLevelOuter[0] = edgeLevel(1, 2);
    gl_TessLevelOuter[1] = edgeLevel(2, 0);
    gl_TessLevelOuter[2] = edgeLevel(0, 1);
    float spacing = allowedSpacing(length((eye[0] + eye[1] + eye[2]) / 3.0));
    float texels = area(vertUv[0] * mapTexels, vertUv[1] * mapTexels, vertUv[2] * mapTexels) / (spacing * spacing);
    float pixels = behind ? 3.0e38 : area(screen[0], screen[1], screen[2]);
    gl_TessLevelInner[0] = level(sqrt(4.0 / 3.0 * min(texels, pixels)));
}
