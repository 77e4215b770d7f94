// What the vertex shader (the lecture's variant) and the tessellation evaluation shader hand on to the
// fragment shader for one displaced point. Needs common/ads.glsl (the light).
out vec3 varyingNormal;      // camera space: the normal shading uses
out vec3 varyingBaseNormal;  // camera space: the undisplaced surface's normal
out vec3 varyingVertPos;
out vec3 originalVertex;     // object space, displaced
out vec3 objectNormal;       // object space: the normal shading uses
out float varyingHeight;     // the map's height sampled for the displacement
out vec2 tc;

uniform mat4 mv_matrix;
uniform mat4 proj_matrix;
uniform mat4 norm_matrix;

void emitDisplaced(vec3 p, vec3 n, vec3 baseNormal, vec2 uv, float height)
{
    varyingVertPos = (mv_matrix * vec4(p, 1.0)).xyz;
    varyingNormal = (norm_matrix * vec4(n, 1.0)).xyz;
    varyingBaseNormal = (norm_matrix * vec4(baseNormal, 1.0)).xyz;
    originalVertex = p;
    objectNormal = n;
    varyingHeight = height;
    tc = uv;
    gl_Position = proj_matrix * mv_matrix * vec4(p, 1.0);
}
