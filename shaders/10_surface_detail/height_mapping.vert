#version 430
// Step 10.5, height mapping (高度贴图): the lecture's vertex shader. "p" is the vertex position displaced by
// the height map; the slide's /5.0 is height_scale = 0.2. (The slide adds two vec4 with w = 1, so its p has
// w = 2 and the perspective divide halves the object about the origin; here w stays 1.)
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
layout (location=2) in vec2 texCoord;

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "10_surface_detail/height_surface.glsl"
#include "10_surface_detail/displaced_vertex.glsl"

// NORMALS (NORMALS_LECTURE | NORMALS_FROM_HEIGHT): a #define, as every choice is
uniform float lod;     // the mesh's matching mip level: log2 of the texels between two vertices

void main(void)
{   float height = heightAt(texCoord, lod);
    // TODO(displace) begin
    vec3 p = vertPos + vertNormal * (height * height_scale);
    // TODO(displace) end
    vec3 n = NORMALS == NORMALS_LECTURE ? vertNormal : displacedNormal(surfaceAt(texCoord), texCoord, lod);
    emitDisplaced(p, n, vertNormal, texCoord, height);
}
