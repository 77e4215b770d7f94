#version 430
// Step 10.2's `frames` view: each vertex's tangent frame as three short segments, T red, B green, N blue, so
// that the frames the shading uses can be seen. The mesh is drawn once per vertex as 6 line vertices
// (gl::Mesh::drawPerVertex): gl_VertexID / 2 picks the axis, gl_VertexID % 2 the segment's end. T and N
// are transformed as normal_mapping.vert transforms them; B as calc_new_normal.glsl builds it: w·cross(N, T),
// or the lecture's cross(T, N).
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
layout (location=3) in vec4 vertTangent;   // xyz = T, w = sign of B = w·cross(N, T) (docs/architecture.md)
out vec3 lineColor;

#include "common/safe.glsl"
uniform mat4 mv_matrix;
uniform mat4 proj_matrix;
uniform mat4 norm_matrix;
uniform float frameLength;     // object units
uniform int lectureBitangent;  // handedness = lecture

void main(void)
{   vec3 P = (mv_matrix * vec4(vertPos, 1.0)).xyz;
    vec3 N = safeNormalize((norm_matrix * vec4(vertNormal, 1.0)).xyz, vec3(0.0, 0.0, 1.0));
    vec3 T = (norm_matrix * vec4(vertTangent.xyz, 1.0)).xyz;
    int axis = gl_VertexID / 2;   // 0: N, 1: T, 2: B
    float along = float(gl_VertexID % 2) * frameLength;
    if (axis > 0 && !normalizable(T)) {   // no tangent (derivative mode, a pole): N only, T and B off screen
        lineColor = vec3(0.0);
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
        return;
    }
    vec3 direction = N;
    lineColor = vec3(0.0, 0.0, 1.0);
    if (axis > 0) {
        T = normalize(T);
        vec3 B = lectureBitangent != 0 ? cross(T, N) : vertTangent.w * cross(N, T);
        direction = axis == 1 ? T : B;
        lineColor = axis == 1 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    }
    gl_Position = proj_matrix * vec4(P + along * direction, 1.0);
}
