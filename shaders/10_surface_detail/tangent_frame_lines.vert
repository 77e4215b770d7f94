#version 430
// Step 10.2's `frames` view: each vertex's tangent frame, passed on in camera space to the geometry shader,
// transformed as normal_mapping.vert transforms it.
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
layout (location=3) in vec4 vertTangent;   // xyz = T, w = sign of B = w·cross(N, T) (docs/architecture.md)
out vec3 framePos;
out vec3 frameNormal;
out vec4 frameTangent;

uniform mat4 mv_matrix;
uniform mat4 norm_matrix;

void main(void)
{   framePos = (mv_matrix * vec4(vertPos, 1.0)).xyz;
    frameNormal = (norm_matrix * vec4(vertNormal, 1.0)).xyz;
    frameTangent = vec4((norm_matrix * vec4(vertTangent.xyz, 1.0)).xyz, vertTangent.w);
}
