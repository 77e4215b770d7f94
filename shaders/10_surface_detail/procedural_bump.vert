#version 430
// Step 10.1, procedural bump mapping: the textbook's Blinn-Phong vertex shader, plus the object-space
// position the fragment shader perturbs with.
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
out vec3 varyingNormal;     // camera space
out vec3 varyingLightDir;   // camera space, surface to light
out vec3 varyingVertPos;    // camera space
out vec3 originalVertex;    // object space: the bump's domain

#include "common/ads.glsl"
uniform mat4 mv_matrix;
uniform mat4 proj_matrix;
uniform mat4 norm_matrix;   // inverse transpose of mv_matrix

void main(void)
{   varyingVertPos = (mv_matrix * vec4(vertPos,1.0)).xyz;
    varyingLightDir = light.position - varyingVertPos;
    varyingNormal = (norm_matrix * vec4(vertNormal,1.0)).xyz;
    originalVertex = vertPos;
    gl_Position = proj_matrix * mv_matrix * vec4(vertPos,1.0);
}
