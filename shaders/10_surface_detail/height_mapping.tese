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

// NORMALS (NORMALS_LECTURE | NORMALS_FROM_HEIGHT): a #define, as every choice is
uniform vec2 mapTexels;   // texels per unit of u and v
uniform float lod;        // the patch mesh's own level: log2 of the texels between two of its vertices
uniform int max_tess_level;

float texelsBetween(int a, int b)
{
    return length((patchUv[b] - patchUv[a]) * mapTexels);
}

// The mip level this vertex's normal is taken at: no finer than the spacing of the vertices around it, or it
// is a point sample of slopes the vertices cannot carry, and the interpolated normals show shards where
// max_tess_level caps the split (the height stays at lodAt: the closest to the full-resolution surface). A corner, shared with patches that split their edges differently, takes the spacing of an
// edge split at the most segments (a function of its position only, so every patch moves it alike); a vertex
// on an edge that edge's spacing (both patches split an edge alike); an inside vertex its patch's.
float normalLod(vec3 P)
{
    vec3 c = gl_TessCoord;
    if (int(c.x == 0.0) + int(c.y == 0.0) + int(c.z == 0.0) == 2)
        return max(lodAt(P), lod - log2(float(min(max_tess_level, gl_MaxTessGenLevel))));
    float spacing;   // texels between this vertex and its neighbours
    if (c.x == 0.0) spacing = texelsBetween(1, 2) / gl_TessLevelOuter[0];
    else if (c.y == 0.0) spacing = texelsBetween(2, 0) / gl_TessLevelOuter[1];
    else if (c.z == 0.0) spacing = texelsBetween(0, 1) / gl_TessLevelOuter[2];
    else {   // the inside of a triangle at inner level n holds about 3n²/4 vertices (height_mapping.tesc)
        vec2 e1 = (patchUv[1] - patchUv[0]) * mapTexels, e2 = (patchUv[2] - patchUv[0]) * mapTexels;
        spacing = sqrt(4.0 / 3.0 * 0.5 * abs(e1.x * e2.y - e1.y * e2.x)) / gl_TessLevelInner[0];
    }
    return max(lodAt(P), log2(max(spacing, 1.0)));
}

void main(void)
{   vec2 uv = gl_TessCoord.x * patchUv[0] + gl_TessCoord.y * patchUv[1] + gl_TessCoord.z * patchUv[2];
    Surface S = surfaceAt(uv);
    float height = heightAt(uv, lodAt(S.P));
    // HIDDEN(displace) begin
    vec3 p = S.P + S.N * (height * height_scale);
    // kit: vec3 p = S.P;   // the reference displaces here as TODO(displace) in height_mapping.vert does
    // HIDDEN(displace) end
    vec3 n = NORMALS == NORMALS_LECTURE ? S.N : displacedNormal(S, uv, normalLod(S.P));
    emitDisplaced(p, n, S.N, uv, height);
    countEvent(COUNT_TES_RUNS);
}
