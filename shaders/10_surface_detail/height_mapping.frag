#version 430
// Step 10.5, height mapping: the displaced surface lit with the lecture's ADS model, its colour texture in
// place of the material's colour (the lecture's moon), and, for the panel, its height and normal error
// against the full-resolution surface: the map sampled at this fragment's uv at level 0.
#if CGLAB_EARLY_FRAGMENT_TESTS
layout (early_fragment_tests) in;   // the error counts see only the fragments that pass the depth test
#endif
in vec3 varyingNormal;
in vec3 varyingBaseNormal;
in vec3 varyingVertPos;
in vec3 originalVertex;
in vec3 objectNormal;
in float varyingHeight;
in vec2 tc;
out vec4 fragColor;

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "common/counters.glsl"
#include "common/aov.glsl"
#include "10_surface_detail/height_surface.glsl"
#include "10_surface_detail/error_ramp.glsl"

layout (binding=0) uniform sampler2D t;   // for texture
uniform bool useColorMap;    // else tinted by height
uniform vec2 heightRange;    // the map's lowest and highest value
uniform float invRelief;     // 1 / (|height_scale| · relief of the map); 0 when too flat to measure
// VIEW (VIEW_SHADED | VIEW_HEIGHT_ERROR | VIEW_NORMAL_ERROR) is a #define, not a uniform: the shaded
// picture's program then has no error code, and the two object-space varyings it reads are not interpolated

// Hypsometric tint: green lowland, brown slopes, snow on the highest tenth.
vec3 tint(float height)
{
    float x = clamp((height - heightRange.x) / max(heightRange.y - heightRange.x, 1e-6), 0.0, 1.0);
    vec3 low = vec3(0.35, 0.60, 0.30), mid = vec3(0.70, 0.60, 0.45), high = vec3(1.0);
    return x < 0.9 ? mix(low, mid, x / 0.9) : mix(mid, high, (x - 0.9) / 0.1);
}

void main(void)
{   vec3 N = safeNormalize(varyingNormal, safeNormalize(varyingBaseNormal, vec3(0.0, 0.0, 1.0)));
    vec3 L = safeNormalize(light.position - varyingVertPos, N);
    vec3 V = safeNormalize(-varyingVertPos, N);
    vec3 H = safeNormalize(L + V, N);
    vec4 texel = useColorMap ? texture(t, tc) : vec4(tint(varyingHeight), 1.0);   // standard texture
    fragColor = texel * adsColor(dot(L, N), dot(H, N));

    if (MEASURING || VIEW != VIEW_SHADED) {
        // the full-resolution surface at this uv: height s·h and normal from level 0
        // HIDDEN(displace) begin
        float heightError = abs(heightAbove(originalVertex) - height_scale * heightAt(tc, 0.0)) * invRelief;
        // kit: float heightError = 0.0;   // the reference measures the displacement TODO(displace) makes
        // HIDDEN(displace) end
        vec3 exact = displacedNormal(surfaceAt(tc), tc, 0.0);
        vec3 used = safeNormalize(objectNormal, exact);
        float normalError = atan(length(cross(used, exact)), dot(used, exact));   // radians, exact when small
        countEvent(COUNT_FRAGMENTS);
        countMax(COUNT_MAX_HEIGHT_ERROR, heightError);
        countMax(COUNT_MAX_NORMAL_ERROR, degrees(normalError));
        countSum(COUNT_HEIGHT_ERROR2, min(heightError, 10.0) * min(heightError, 10.0));
        countSum(COUNT_NORMAL_ERROR2, normalError * normalError);
        if (VIEW == VIEW_HEIGHT_ERROR) fragColor = errorColour(100.0 * heightError);   // red 1 %, yellow 10 %
        if (VIEW == VIEW_NORMAL_ERROR) fragColor = errorColour(degrees(normalError));  // red 1°, yellow 10°
    }

    aovWrite(AOV_NORMAL, N);
    aovWrite(AOV_GEONORMAL, varyingBaseNormal);
    aovWrite(AOV_POSITION, originalVertex);
    aovWrite(AOV_EYEPOS, varyingVertPos);
    aovWrite(AOV_UV, vec3(tc, 0.0));
    aovWrite(AOV_HEIGHT, vec3(varyingHeight));
}
