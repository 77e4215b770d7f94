// Step 10.5's height field, shared by its vertex, tessellation and fragment shaders: the map's height at a
// surface point, the undisplaced surface of each object, and the normal of the displaced surface.
// Needs common/safe.glsl and the OBJECT_* defines.
layout (binding=1) uniform sampler2D h;   // for heightmap (the lecture's binding)
uniform float height_scale;      // the lecture's 1/5.0
// OBJECT (OBJECT_TERRAIN | OBJECT_MOON): a #define, as every choice is
uniform vec2 postFirst, postLast;  // st of uv 0 and 1: a terrain's first and last texel centres, the moon's 0 and 1
uniform bool wrapU;              // the moon's u repeats; a terrain's border is one-sided
uniform bool colourHeight;       // a colour image: its Rec.709 luminance is the height

const float PI = 3.14159265358979;

// The height map at uv. textureLod, never texture(): a vertex shader has no derivatives to pick a mip
// level, and anisotropic filtering there gives wrong heights (docs/architecture.md).
float heightAt(vec2 uv, float lod)
{
    vec4 texel = textureLod(h, mix(postFirst, postLast, uv), lod);
    return colourHeight ? dot(texel.rgb, vec3(0.2126, 0.7152, 0.0722)) : texel.r;
}

// (∂h/∂u, ∂h/∂v) by central differences one texel of level `lod` apart, one-sided at a border: second
// order inside, first order on the border line.
vec2 heightGradient(vec2 uv, float lod)
{
    vec2 texel = exp2(lod) / (vec2(textureSize(h, 0)) * abs(postLast - postFirst));   // in uv
    vec2 lo = uv - texel, hi = uv + texel;
    if (!wrapU) { lo.x = max(lo.x, 0.0); hi.x = min(hi.x, 1.0); }
    lo.y = max(lo.y, 0.0); hi.y = min(hi.y, 1.0);
    return vec2((heightAt(vec2(hi.x, uv.y), lod) - heightAt(vec2(lo.x, uv.y), lod)) / (hi.x - lo.x),
                (heightAt(vec2(uv.x, hi.y), lod) - heightAt(vec2(uv.x, lo.y), lod)) / (hi.y - lo.y));
}

// The undisplaced surface at uv: point P, unit normal N, tangents Pu = ∂P/∂u and Pv = ∂P/∂v, and how
// N turns with P (∂N/∂u = curvature · Pu): 0 for the flat terrain, 1 for the unit sphere, where N = P.
struct Surface { vec3 P, N, Pu, Pv; float curvature; };

Surface surfaceAt(vec2 uv)
{
    if (OBJECT == OBJECT_TERRAIN)   // planeGrid(2): x = 2u − 1, z = 1 − 2v, facing +y
        return Surface(vec3(2.0*uv.x - 1.0, 0.0, 1.0 - 2.0*uv.y), vec3(0.0, 1.0, 0.0),
                       vec3(2.0, 0.0, 0.0), vec3(0.0, 0.0, -2.0), 0.0);
    // the lecture's sphere: y = cos(π − πv), x = −cos(2πu)·r, z = sin(2πu)·r with r = sin(πv)
    float phi = 2.0*PI*uv.x, theta = PI*uv.y, r = sin(theta);
    vec3 P = vec3(-cos(phi)*r, -cos(theta), sin(phi)*r);
    return Surface(P, P, 2.0*PI*r * vec3(sin(phi), 0.0, cos(phi)),
                   PI * vec3(-cos(phi)*cos(theta), sin(theta), sin(phi)*cos(theta)), 1.0);
}

// The normal of the displaced surface P + N·s·h. Pu ⟂ Pv on both surfaces, and then exactly
//   N' ∝ (1 + curvature·s·h)·N − s·(h_u·Pu/|Pu|² + h_v·Pv/|Pv|²),
// on the terrain (−s·h_u/2, 1, s·h_v/2). At a pole Pu vanishes and only the v term is left. With s < 0 the
// relief turns inwards and the normal tilts the other way; where 1 + s·h < 0 the sphere turns inside out
// and N' with it, still pointing away from the centre.
vec3 displacedNormal(Surface S, vec2 uv, float lod)
{
    // TODO(normal) begin
    vec2 slope = height_scale * heightGradient(uv, lod);
    float pu2 = dot(S.Pu, S.Pu), pv2 = dot(S.Pv, S.Pv);
    vec3 n = (1.0 + S.curvature * height_scale * heightAt(uv, lod)) * S.N;
    if (pu2 > 1e-12) n -= slope.x / pu2 * S.Pu;
    if (pv2 > 1e-12) n -= slope.y / pv2 * S.Pv;
    return safeNormalize(n, S.N);
    // TODO(normal) end
}

// How far a point lies above the undisplaced surface: the terrain's y, the sphere's radius − 1.
float heightAbove(vec3 p)
{
    return OBJECT == OBJECT_TERRAIN ? p.y : length(p) - 1.0;
}
