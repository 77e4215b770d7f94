#version 430
// Step 10.4, mipmapping normal maps (法线贴图的多级渐远纹理): the lecture's calcNewNormal() on surfaces seen
// from far away. Without a mip chain a pixel covering many texels takes one of them, a different one in
// every frame as the camera moves: the shimmer. A mip chain averages the texels first; but the average of
// differing unit normals is shorter than 1 and normalize() throws that length away, so a distant bumpy
// surface looks as smooth and shiny as a flat one. Toksvig's factor reads the spread back from the length.
// The filter itself (none, nearest, trilinear, anisotropic) is the sampler's, chosen in C++.
in vec3 varyingLightDir;
in vec3 varyingVertPos;
in vec3 varyingNormal;
in vec3 varyingTangent;
in float varyingTangentSign;
in vec3 originalVertex;
in vec2 tc;
out vec4 fragColor;

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "common/counters.glsl"
#include "common/aov.glsl"
#include "common/lod.glsl"

// MIP (MIP_NONE | _NEAREST | _TRILINEAR | _ANISOTROPIC | _TOKSVIG): a #define, as every choice is
// VIEW (VIEW_SHADED | _MIP_LEVEL | _NORMAL_LENGTH | _TOKSVIG_FACTOR): a #define, so a shaded frame has no debug-view code
uniform float shininess;   // the lecture's material.shininess; the exponent is 3 * shininess (ads.glsl)
uniform int aniso;         // the sampler's anisotropic degree: the level lod.glsl computes where GL cannot query it

// Per-frame sums for the panel, in fixed point (1/256): they overflow beyond ~16 M fragments a frame.
#include "10_surface_detail/calc_new_normal.glsl"

// Toksvig (2005). The unit normals under a pixel spread about their mean direction with a variance σ²; the
// length of their average is then |Na| ≈ 1 / (1 + σ²), so σ² = (1 − |Na|) / |Na|. The Blinn-Phong lobe
// cos^s φ ≈ exp(−s φ² / 2) is a Gaussian of variance 1/s in φ; seen through normals spread by σ² it is one of
// variance 1/s + σ², i.e. of exponent
//     s' = s / (1 + s σ²) = ft · s,   ft = |Na| / (|Na| + s (1 − |Na|)),
// ft = 1 at |Na| = 1 (no spread). |Na| above 1 (16-bit rounding) counts as 1; the floor keeps a zero
// average (opposite normals) from 0/0.
float toksvigFactor(float lengthNa, float s)
{
    float na = clamp(lengthNa, 1e-4, 1.0);
    return na / (na + s * (1.0 - na));
}

// The mip level the sampler reads, as a colour: 0 red, 1 yellow, 2 green, 3 cyan, 4 blue, 5 magenta, then
// around again; between two levels (trilinear) the colours blend.
vec3 levelColor(float level)
{
    vec3 hue = clamp(abs(mod(level + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    return mix(hue, vec3(1.0), 0.15);
}

void main(void)
{   vec3 N = calcNewNormal();
    // The same lookup calcNewNormal() made (same tc, same footprint): the filtered map normal before its
    // normalize(). The TBN matrix is orthonormal, so this is also the length of tbn * retrievedNormal.
    float lengthNa = length(texture(normMap, tc).xyz * 2.0 - 1.0);
    float level = mipLevel(normMap, tc, MIP != MIP_NONE, MIP == MIP_ANISOTROPIC ? float(aniso) : 1.0);

    // the exponent 3·shininess widens to ft·3·shininess; keeping the lobe's integral over the hemisphere,
    // 2π / (s + 1), its height scales by (1 + s') / (1 + s). An exponent below 1 is no highlight any more:
    // the floor also keeps pow() away from 0⁰.
    float s = 3.0 * shininess;
    float ft = MIP == MIP_TOKSVIG ? toksvigFactor(lengthNa, s) : 1.0;
    float sCorrected = max(ft * s, 1.0);
    vec3 L = safeNormalize(varyingLightDir, N);
    vec3 V = safeNormalize(-varyingVertPos, N);
    vec3 H = safeNormalize(L + V, N);
    fragColor = adsColor(dot(L, N), dot(H, N), sCorrected / 3.0, (1.0 + sCorrected) / (1.0 + s));

    countEvent(COUNT_FRAGMENTS);
    countSum(COUNT_LEVEL, level);
    countSum(COUNT_LENGTH, clamp(lengthNa, 0.0, 2.0));
    if (MIP == MIP_TOKSVIG) {
        countEvent(COUNT_TOKSVIG);
        countSum(COUNT_FACTOR, ft);
    }
    // debug views: raw values in grey (|Na|, ft) so that a test reads them back exactly
    if (VIEW == VIEW_MIP_LEVEL) fragColor = vec4(levelColor(level), 1.0);
    if (VIEW == VIEW_NORMAL_LENGTH) fragColor = vec4(vec3(lengthNa), 1.0);
    if (VIEW == VIEW_TOKSVIG_FACTOR) fragColor = vec4(vec3(toksvigFactor(lengthNa, s)), 1.0);

    aovWrite(AOV_NORMAL, N);
    aovWrite(AOV_GEONORMAL, varyingNormal);
    aovWrite(AOV_TANGENT, usedTangent);
    aovWrite(AOV_BITANGENT, usedBitangent);
    aovWrite(AOV_POSITION, originalVertex);
    aovWrite(AOV_EYEPOS, varyingVertPos);
    aovWrite(AOV_UV, vec3(tc, 0.0));
}
