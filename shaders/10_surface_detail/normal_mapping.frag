#version 430
// Step 10.2, normal mapping (法线贴图): the normal comes from a map, expressed in tangent space and turned
// into camera space per fragment (calcNewNormal, the lecture's).
in vec3 varyingLightDir;
in vec3 varyingVertPos;
in vec3 varyingNormal;
in vec3 varyingTangent;
in float varyingTangentSign;
in vec4 varyingReferenceTangent;
in vec3 originalVertex;
in vec2 tc;
out vec4 fragColor;

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "common/counters.glsl"
#include "common/aov.glsl"

// SPACE (SPACE_TANGENT | SPACE_WORLD): a #define, as every choice is
// VIEW (VIEW_SHADED | _NORMAL_MAP | _TANGENT | _BITANGENT | _NORMAL | _TANGENT_ERROR): a #define, so a shaded
// frame has no debug-view code
uniform mat4 mv_matrix;
uniform mat4 v_matrix;     // world to camera, for space = world
uniform bool analyticSphere;  // the object is the lecture's sphere: its exact tangent is cross(Y, P)
uniform bool storedTangents;  // a file's own tangents, the generated ones in varyingReferenceTangent
uniform float capY;           // |y| above which a point lies in a polar-cap triangle

#include "10_surface_detail/calc_new_normal.glsl"

// "Why tangent space": the map's normal taken as a world-space direction, whatever the surface's facing.
vec3 worldSpaceNormal()
{
    usedTangent = vec3(0.0);
    usedBitangent = vec3(0.0);
    // HIDDEN(normal) begin
    vec3 retrievedNormal = texture(normMap, tc).xyz * 2.0 - 1.0;
    // kit: vec3 retrievedNormal = vec3(0.0, 0.0, 1.0);   // the reference decodes the map as TODO(normal) does
    // HIDDEN(normal) end
    return safeNormalize(mat3(v_matrix) * retrievedNormal, normalize(varyingNormal));
}

// Angle in degrees between the tangent used and the sphere's exact one, or a file's stored tangent and the
// generated one (180° where their w differ); -1 where it is undefined.
float tangentErrorDeg()
{
    if (storedTangents) {
        if (sign(varyingReferenceTangent.w) != sign(varyingTangentSign)) return 180.0;
        vec3 n = safeNormalize(varyingNormal, vec3(0.0, 0.0, 1.0));   // made perpendicular as calcNewNormal does
        vec3 generated = safeNormalize(varyingReferenceTangent.xyz, usedTangent);
        generated = safeNormalize(generated - dot(generated, n) * n, usedTangent);
        return degrees(acos(clamp(dot(usedTangent, generated), -1.0, 1.0)));
    }
    vec3 exact = cross(vec3(0.0, 1.0, 0.0), originalVertex);
    if (!analyticSphere || length(exact) < 1e-6) return -1.0;
    exact = normalize(mat3(mv_matrix) * exact);
    return degrees(acos(clamp(dot(usedTangent, exact), -1.0, 1.0)));
}

void main(void)
{   vec3 N = SPACE == SPACE_TANGENT ? calcNewNormal() : worldSpaceNormal();
    vec3 L = safeNormalize(varyingLightDir, N);
    vec3 V = safeNormalize(-varyingVertPos, N);
    vec3 H = safeNormalize(L + V, N);
    fragColor = adsColor(dot(L, N), dot(H, N));

    countEvent(COUNT_FRAGMENTS);
    // only where it is measured or shown: computed in every frame it cost 20 % of the default frame
    float err = SPACE == SPACE_TANGENT && (MEASURING || VIEW == VIEW_TANGENT_ERROR) ? tangentErrorDeg() : -1.0;
    if (err >= 0.0) {
        countMax(COUNT_MAX_ERROR, err);
        if (abs(originalVertex.y) > capY) countMax(COUNT_MAX_CAP_ERROR, err);
    }
    if (VIEW == VIEW_NORMAL_MAP) fragColor = vec4(texture(normMap, tc).rgb, 1.0);
    if (VIEW == VIEW_TANGENT) fragColor = vec4(usedTangent * 0.5 + 0.5, 1.0);
    if (VIEW == VIEW_BITANGENT) fragColor = vec4(usedBitangent * 0.5 + 0.5, 1.0);
    if (VIEW == VIEW_NORMAL) fragColor = vec4(N * 0.5 + 0.5, 1.0);
    if (VIEW == VIEW_TANGENT_ERROR)   // black 0°, red 1°, yellow 10°, white 90°; blue: no exact frame
        fragColor = err < 0.0 ? vec4(0.0, 0.0, 0.4, 1.0)
                              : vec4(clamp(err, 0.0, 1.0), clamp(log(max(err, 1.0)) / log(10.0), 0.0, 1.0),
                                     clamp(log(max(err / 10.0, 1.0)) / log(9.0), 0.0, 1.0), 1.0);

    aovWrite(AOV_NORMAL, N);
    aovWrite(AOV_GEONORMAL, varyingNormal);
    aovWrite(AOV_TANGENT, usedTangent);
    aovWrite(AOV_BITANGENT, usedBitangent);
    aovWrite(AOV_POSITION, originalVertex);
    aovWrite(AOV_EYEPOS, varyingVertPos);
    aovWrite(AOV_UV, vec3(tc, 0.0));
}
