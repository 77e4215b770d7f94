#version 430
// Step 10.2's `frames` view: from each triangle's corners, three short segments, T red, B green, N blue, so
// that the frames the shading uses can be seen (a vertex shared by six triangles is drawn six times over the
// same pixels). B as calc_new_normal.glsl builds it: w·cross(N, T), or the lecture's cross(T, N).
layout (triangles) in;
layout (line_strip, max_vertices = 18) out;
in vec3 framePos[];
in vec3 frameNormal[];
in vec4 frameTangent[];
out vec3 lineColor;

#include "common/safe.glsl"
uniform mat4 proj_matrix;
uniform float frameLength;     // object units
uniform int lectureBitangent;  // handedness = lecture

void segment(vec3 from, vec3 direction, vec3 color)
{   lineColor = color;
    gl_Position = proj_matrix * vec4(from, 1.0);
    EmitVertex();
    gl_Position = proj_matrix * vec4(from + frameLength * direction, 1.0);
    EmitVertex();
    EndPrimitive();
}

void main(void)
{   for (int k = 0; k < 3; ++k) {
        vec3 N = safeNormalize(frameNormal[k], vec3(0.0, 0.0, 1.0));
        segment(framePos[k], N, vec3(0.0, 0.0, 1.0));
        if (!normalizable(frameTangent[k].xyz)) continue;  // no tangent (derivative mode, a pole): N only
        vec3 T = normalize(frameTangent[k].xyz);
        vec3 B = lectureBitangent != 0 ? cross(T, N) : frameTangent[k].w * cross(N, T);
        segment(framePos[k], T, vec3(1.0, 0.0, 0.0));
        segment(framePos[k], B, vec3(0.0, 1.0, 0.0));
    }
}
