#version 430
// Step 10.6, parallax occlusion mapping (视差遮蔽贴图): the plane stays flat, and every texture lookup moves
// to where the view ray meets the height field under it (parallax_march.glsl); the normal and the colour
// are read there, and lit with the lecture's ADS model.
in vec3 varyingLightDir;
in vec3 varyingVertPos;
in vec3 varyingNormal;
in vec3 varyingTangent;
in vec3 varyingBitangent;
in vec3 originalVertex;
in vec2 st;
out vec4 fragColor;

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "common/counters.glsl"
#include "common/aov.glsl"
#include "10_surface_detail/error_ramp.glsl"
#include "10_surface_detail/parallax_march.glsl"

layout (binding=0) uniform sampler2D colourTex;   // the wall's colour
layout (binding=1) uniform sampler2D normalTex;   // the wall's tangent-space normal map
// SURFACE (SURFACE_WALL | SURFACE_TERRAIN), SELF_SHADOW and VIEW are #defines: the march toward the light and
// the other surface's lookups are not in a program that does not use them
// VIEW (VIEW_SHADED | VIEW_STEPS | VIEW_UV_SHIFT): a #define, so a shaded frame has no debug-view code

// The terrain's normal in tangent space: the slope of s·h by central differences one texel apart, as the
// units of T and B see it (stPerUnit); the wall's from its normal map.
vec3 tangentNormal(vec2 at, vec2 dx, vec2 dy)
{
    if (SURFACE == SURFACE_WALL) return textureGrad(normalTex, at, dx, dy).xyz * 2.0 - 1.0;
    vec2 texel = 1.0 / vec2(textureSize(heightTex, 0));
    float hx = textureLod(heightTex, at + vec2(texel.x, 0.0), 0.0).r - textureLod(heightTex, at - vec2(texel.x, 0.0), 0.0).r;
    float hy = textureLod(heightTex, at + vec2(0.0, texel.y), 0.0).r - textureLod(heightTex, at - vec2(0.0, texel.y), 0.0).r;
    vec2 slope = height_scale * stPerUnit * vec2(hx, hy) / (2.0 * texel);   // units up per unit along T, B
    return vec3(-slope, 1.0);
}

void main(void)
{   // derivatives of the unshifted st, taken before any branch: at a step in the shifted st (the edge of a
    // stone) its own derivatives would jump and pick the smallest mip level, a line of wrong texels
    vec2 dx = dFdx(st), dy = dFdy(st);
    vec3 N = safeNormalize(varyingNormal, vec3(0.0, 0.0, 1.0));
    vec3 T = safeNormalize(varyingTangent, anyPerpendicular(N));
    vec3 B = safeNormalize(varyingBitangent, cross(N, T));
    mat3 tbn = mat3(T, B, N);
    vec3 toEye = safeNormalize(-varyingVertPos, N), toLight = safeNormalize(varyingLightDir, N);
    vec3 V = toEye * tbn;    // in tangent space: transpose(tbn)·toEye = (V·T, V·B, V·N)

    float tHit;
    vec2 shifted = shiftedSt(st, V, tHit);
    float visibility = SELF_SHADOW ? lightVisibility(shifted, tHit, toLight * tbn) : 1.0;

    vec3 n = safeNormalize(tbn * tangentNormal(shifted, dx, dy), N);
    vec3 H = safeNormalize(toLight + toEye, n);
    vec4 texel = SURFACE == SURFACE_WALL ? textureGrad(colourTex, shifted, dx, dy) : vec4(1.0);
    // the shadow takes the light's diffuse and specular terms, the ambient stays
    fragColor = texel * adsColor(dot(toLight, n) * visibility, dot(H, n), material.shininess, visibility);

    float shiftTexels = length((shifted - st) * vec2(textureSize(heightTex, 0)));
    countEvent(COUNT_FRAGMENTS);
    countSum(COUNT_LOOKUPS, heightLookups);
    countMax(COUNT_MAX_LOOKUPS, heightLookups);
    countSum(COUNT_SHIFT, shiftTexels);
    countMax(COUNT_MAX_SHIFT, shiftTexels);
    if (VIEW == VIEW_STEPS) fragColor = errorColour(heightLookups);   // red 1 lookup, yellow 10, white 100
    if (VIEW == VIEW_UV_SHIFT) fragColor = errorColour(shiftTexels);  // red 1 texel, yellow 10, white 100

    aovWrite(AOV_NORMAL, n);
    aovWrite(AOV_GEONORMAL, N);
    aovWrite(AOV_TANGENT, T);
    aovWrite(AOV_BITANGENT, B);
    aovWrite(AOV_POSITION, originalVertex);
    aovWrite(AOV_EYEPOS, varyingVertPos);
    aovWrite(AOV_UV, vec3(shifted, 0.0));
}
