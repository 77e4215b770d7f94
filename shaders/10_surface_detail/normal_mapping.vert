#version 430
// Step 10.2, normal mapping: the textbook's vertex shader, passing the tangent on to the fragment shader.
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
layout (location=2) in vec2 texCoord;
layout (location=3) in vec4 vertTangent;   // xyz = T, w = sign of B = w·cross(N, T) (docs/architecture.md)
layout (location=4) in vec4 vertReferenceTangent;  // tangents=stored: the generated tangent, for the error view
out vec3 varyingLightDir;
out vec3 varyingVertPos;
out vec3 varyingNormal;
out vec3 varyingTangent;
out float varyingTangentSign;
out vec4 varyingReferenceTangent;
out vec3 originalVertex;
out vec2 tc;

#include "common/ads.glsl"
uniform mat4 mv_matrix;
uniform mat4 proj_matrix;
uniform mat4 norm_matrix;
uniform vec2 tiling;   // map repeats across u and v

void main(void)
{   varyingVertPos = (mv_matrix * vec4(vertPos,1.0)).xyz;
    varyingLightDir = light.position - varyingVertPos;
    varyingNormal = (norm_matrix * vec4(vertNormal,1.0)).xyz;
    varyingTangent = (norm_matrix * vec4(vertTangent.xyz,1.0)).xyz;
    varyingTangentSign = vertTangent.w;
    varyingReferenceTangent = vec4((norm_matrix * vec4(vertReferenceTangent.xyz,1.0)).xyz, vertReferenceTangent.w);
    originalVertex = vertPos;
    tc = texCoord * tiling;
    gl_Position = proj_matrix * mv_matrix * vec4(vertPos,1.0);
}
