#version 430
// Step 10.3, the moon: the textbook's normal-mapping vertex shader. The vertex's uv goes out as
// varyingTexCoord: the fragment shader decides which uv its lookups use (the vertex's or one per pixel).
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
layout (location=2) in vec2 texCoord;
layout (location=3) in vec4 vertTangent;   // xyz = T, w = sign of B = w·cross(N, T); absent in mode texture
out vec3 varyingLightDir;
out vec3 varyingVertPos;
out vec3 varyingNormal;
out vec3 varyingTangent;
out float varyingTangentSign;
out vec3 originalVertex;
out vec2 varyingTexCoord;

#include "common/ads.glsl"
uniform mat4 mv_matrix;
uniform mat4 proj_matrix;
uniform mat4 norm_matrix;

void main(void)
{   varyingVertPos = (mv_matrix * vec4(vertPos,1.0)).xyz;
    varyingLightDir = light.position - varyingVertPos;
    varyingNormal = (norm_matrix * vec4(vertNormal,1.0)).xyz;
    varyingTangent = (norm_matrix * vec4(vertTangent.xyz,1.0)).xyz;
    varyingTangentSign = vertTangent.w;
    originalVertex = vertPos;
    varyingTexCoord = texCoord;
    gl_Position = proj_matrix * mv_matrix * vec4(vertPos,1.0);
}
