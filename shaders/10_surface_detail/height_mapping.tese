#version 430
// Step 10.5, tessellation variant: every tessellated vertex is placed on the object's surface at its uv and
// moved along the normal by the height map, exactly as the lecture's vertex shader moves a mesh vertex.
layout (triangles, equal_spacing, ccw) in;
in vec2 patchUv[];

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "common/counters.glsl"
#include "10_surface_detail/height_surface.glsl"
#include "10_surface_detail/displaced_vertex.glsl"
#include "10_surface_detail/tess_error.glsl"

uniform int normals;   // NORMALS_LECTURE | NORMALS_FROM_HEIGHT

void main(void)
{   vec2 uv = gl_TessCoord.x * patchUv[0] + gl_TessCoord.y * patchUv[1] + gl_TessCoord.z * patchUv[2];
    Surface S = surfaceAt(uv);
    float lod = lodAt(S.P);
    float height = heightAt(uv, lod);
    // HIDDEN(displace) begin
    vec3 p = S.P + S.N * (height * height_scale);
    // kit: vec3 p = S.P;   // the reference displaces here as TODO(displace) in height_mapping.vert does
    // HIDDEN(displace) end
    vec3 n = normals == NORMALS_LECTURE ? S.N : displacedNormal(S, uv, lod);
    emitDisplaced(p, n, S.N, uv, height);
    countEvent(COUNT_TES_RUNS);
}
