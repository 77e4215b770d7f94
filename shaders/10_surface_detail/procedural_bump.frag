#version 430
// Step 10.1, procedural bump mapping (过程式凹凸贴图): the normal is changed at run time by a function,
// N += a·sin(b·P) per component, P the object-space position. No texture, no tangent.
in vec3 varyingNormal;
in vec3 varyingLightDir;
in vec3 varyingVertPos;
in vec3 originalVertex;    // passed in from vertex shader
out vec4 fragColor;

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "common/counters.glsl"
#include "common/aov.glsl"

uniform float a;       // a controls height of bumps
uniform float b;       // b controls width of bumps
// VARIANT (VARIANT_LECTURE | VARIANT_SURFACE_GRADIENT): a #define, as every choice is
// VIEW (VIEW_SHADED | VIEW_NORMAL | VIEW_GEONORMAL | VIEW_FLIPPED): a #define, so a shaded frame has no debug-view code

void main(void)
{   vec3 geoN = safeNormalize(varyingNormal, vec3(0.0, 0.0, 1.0));
    vec3 N;
    if (VARIANT == VARIANT_LECTURE) {
        // TODO(bump) begin
        float x = originalVertex.x;
        float y = originalVertex.y;
        float z = originalVertex.z;
        N.x = varyingNormal.x + a*sin(b*x);    // perturb normal using sine
        N.y = varyingNormal.y + a*sin(b*y);
        N.z = varyingNormal.z + a*sin(b*z);
        // TODO(bump) end
    } else {
        // Surface gradient (Mikkelsen 2010): keep only the part of the perturbation d that lies in the
        // tangent plane. Then N = n + d_t with d_t ⟂ n, |N| >= 1 and dot(N, n) > 0: no normal can face
        // away, where the lecture's formula flips 1.4 % of the points at a = 0.75 and 7.6 % at a = 1.
        vec3 d = a * sin(b * originalVertex);
        N = geoN + (d - dot(d, geoN) * geoN);
    }
    // The lecture's N = normalize(N); where N is (numerically) zero it falls back to the geometric
    // normal, and the panel counts how often.
    if (!normalizable(N)) countEvent(COUNT_FALLBACK);
    N = safeNormalize(N, geoN);
    // lighting now utilizes the perturbed normal N
    vec3 L = safeNormalize(varyingLightDir, N);
    vec3 V = safeNormalize(-varyingVertPos, N);
    vec3 H = safeNormalize(L + V, N);
    float cosTheta = dot(L, N);
    float cosPhi = dot(H, N);
    fragColor = adsColor(cosTheta, cosPhi);

    bool flipped = dot(N, geoN) < 0.0;
    countEvent(COUNT_FRAGMENTS);
    if (flipped) countEvent(COUNT_FLIPPED);
    if (VIEW == VIEW_NORMAL) fragColor = vec4(N * 0.5 + 0.5, 1.0);
    if (VIEW == VIEW_GEONORMAL) fragColor = vec4(geoN * 0.5 + 0.5, 1.0);
    if (VIEW == VIEW_FLIPPED && flipped) fragColor = vec4(1.0, 0.0, 0.0, 1.0);

    aovWrite(AOV_NORMAL, N);
    aovWrite(AOV_GEONORMAL, varyingNormal);
    aovWrite(AOV_POSITION, originalVertex);
    aovWrite(AOV_EYEPOS, varyingVertPos);
}
