#version 430
// Step 10.3, the moon (月球例子): the lecture's sphere with the moon's texture, with a normal map, and with
// both, the texture blended into the lighting as the lecture's fragment shader does.
in vec3 varyingLightDir;
in vec3 varyingVertPos;
in vec3 varyingNormal;
in vec3 varyingTangent;
in float varyingTangentSign;
in vec3 originalVertex;
in vec2 varyingTexCoord;
out vec4 fragColor;

#include "common/ads.glsl"
#include "common/safe.glsl"
#include "common/counters.glsl"
#include "common/aov.glsl"
#include "common/lod.glsl"

layout (binding=1) uniform sampler2D s1;   // texture (the normal map is calcNewNormal's normMap, binding 0)
// MODE (MODE_TEXTURE | MODE_NORMAL_MAP | MODE_BOTH) and UV (UV_VERTEX | UV_PER_PIXEL | UV_TARINI): #defines
// VIEW (VIEW_SHADED | VIEW_LOD): a #define, so a shaded frame has no debug-view code

const float PI = 3.14159265358979;

vec2 tc;   // the texture coordinate of every lookup, set first thing in main()
#include "10_surface_detail/calc_new_normal.glsl"

// The vertex's uv: continuous inside every triangle, because the seam's vertices are duplicated (u = 0 and
// u = 1 at the same point). Or u per pixel from the position, inverting x = −cos(2πu), z = sin(2πu): it
// jumps 1 → 0 on the seam meridian, and a 2×2 pixel quad straddling the jump sees |∂u/∂x| ≈ 1, so the
// smallest mip is read there. Tarini's trick (2012) keeps a second u that jumps on the opposite meridian and
// takes the one whose fwidth is smaller; with GL_REPEAT both sample the same texels. Where neither jumps the
// two fwidths are equal but for rounding, so the first must win by a margin: a choice flickering between the
// pixels of one quad would itself be a jump of 1 in u (measured: speckles of the smallest mip otherwise).
vec2 surfaceTexCoord()
{
    if (UV == UV_VERTEX || length(originalVertex.xz) < 1e-6) return varyingTexCoord;   // atan(0, 0): the pole
    float u = atan(originalVertex.z, -originalVertex.x) / (2.0 * PI);   // (-0.5, 0.5]
    float uSeam = fract(u);                    // [0, 1): the mesh's u, jumping at the seam
    float uOpposite = fract(u + 0.5) - 0.5;    // [-0.5, 0.5): jumping on the meridian opposite the seam
    if (UV == UV_PER_PIXEL) return vec2(uSeam, varyingTexCoord.y);
    return vec2(fwidth(uSeam) < fwidth(uOpposite) - 0.001 ? uSeam : uOpposite, varyingTexCoord.y);
}

// The mip level a texture is read at, over its last level: 0 the full image, 1 the 1×1 level.
float mipShare(sampler2D s)
{
    return mipLevel(s, tc) / max(mipLevels(s) - 1.0, 1.0);
}

void main(void)
{   tc = surfaceTexCoord();
    vec3 geoN = safeNormalize(varyingNormal, vec3(0.0, 0.0, 1.0));
    vec3 N = geoN;
    usedTangent = vec3(0.0);   // mode texture: no tangent frame
    usedBitangent = vec3(0.0);
    if (MODE != MODE_TEXTURE) N = calcNewNormal();
    vec3 L = safeNormalize(varyingLightDir, N);
    vec3 V = safeNormalize(-varyingVertPos, N);
    vec3 H = safeNormalize(L + V, N);
    float cosTheta = dot(L, N);
    float cosPhi = dot(H, N);

    if (MODE == MODE_NORMAL_MAP) {
        fragColor = adsColor(cosTheta, cosPhi);   // the lecture's normal-mapped sphere: the material, no texture
    } else {
        // TODO(blend) begin
        vec4 texel = texture(s1, tc);   // standard texture
        // the lecture's blend; globalAmbient is its global.ambient, the shininess tripled as in adsColor
        fragColor = globalAmbient
            + texel * (light.ambient + light.diffuse * max(cosTheta, 0.0)
            + light.specular * pow(max(cosPhi, 0.0), material.shininess * 3.0));
        // TODO(blend) end
        fragColor.a = 1.0;
    }

    // how far the normal map bends the normal: its effect on the moon, for the panel
    float bendDeg = degrees(acos(clamp(dot(N, geoN), -1.0, 1.0)));
    countEvent(COUNT_FRAGMENTS);
    countSum(COUNT_BEND, bendDeg);
    countMax(COUNT_MAX_BEND, bendDeg);

    if (VIEW == VIEW_LOD)   // red: the texture's mip level, green: the normal map's, each over its last level
        fragColor = vec4(MODE == MODE_NORMAL_MAP ? 0.0 : mipShare(s1), MODE == MODE_TEXTURE ? 0.0 : mipShare(normMap),
                         0.0, 1.0);

    aovWrite(AOV_NORMAL, N);
    aovWrite(AOV_GEONORMAL, varyingNormal);
    aovWrite(AOV_TANGENT, usedTangent);
    aovWrite(AOV_BITANGENT, usedBitangent);
    aovWrite(AOV_POSITION, originalVertex);
    aovWrite(AOV_EYEPOS, varyingVertPos);
    aovWrite(AOV_UV, vec3(tc, 0.0));
}
