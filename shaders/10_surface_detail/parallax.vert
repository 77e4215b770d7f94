#version 430
// Step 10.6, parallax occlusion mapping: a flat plane, its tangent frame and texture coordinates passed on
// to the fragment shader, which does all the work.
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
layout (location=2) in vec2 texCoord;
layout (location=3) in vec4 vertTangent;   // xyz = T, w = sign of B = w·cross(N, T) (docs/architecture.md)
out vec3 varyingLightDir;
out vec3 varyingVertPos;
out vec3 varyingNormal;
out vec3 varyingTangent;
out vec3 varyingBitangent;
out vec3 originalVertex;
out vec2 st;

#include "common/ads.glsl"
uniform mat4 mv_matrix;
uniform mat4 proj_matrix;
uniform mat4 norm_matrix;
uniform vec2 stOrigin, stSpan;   // st = stOrigin + uv·stSpan: the wall's tiles, the terrain's texel centres

void main(void)
{   varyingVertPos = (mv_matrix * vec4(vertPos,1.0)).xyz;
    varyingLightDir = light.position - varyingVertPos;
    varyingNormal = mat3(norm_matrix) * vertNormal;
    varyingTangent = mat3(mv_matrix) * vertTangent.xyz;   // a direction in the surface moves with it
    varyingBitangent = vertTangent.w * cross(varyingNormal, varyingTangent);
    originalVertex = vertPos;
    st = stOrigin + texCoord * stSpan;
    gl_Position = proj_matrix * mv_matrix * vec4(vertPos,1.0);
}
