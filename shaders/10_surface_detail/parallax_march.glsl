// Step 10.6, parallax occlusion mapping: where the view ray meets the height field under a flat plane.
//
// The plane is the relief's top; the height field lies under it, its depth below the plane a fraction
// d(st) in [0, 1] of the relief |height_scale| (white on top for height_scale > 0, black on top below 0).
// V is the unit direction toward the eye in tangent space (x along T = ∂P/∂u, y along B = ∂P/∂v, z along N).
// Entering at st, the ray descends the whole relief while it moves P = stPerUnit·|s|·V.xy/V.z in texture
// coordinates, away from the eye; at the fraction t of the relief it is over st − P·t, and it hits the surface
// where t = d(st − P·t). Each mode finds its own estimate tHit of that t (none: 0; Kaneko: the entry depth;
// the marches: layer by layer), and the shifted st is st − P·tHit: with height_scale = 0, P = 0 and the
// shifted st is st itself, bit for bit, in every mode.
// Needs the defines MODE_*.
layout (binding=2) uniform sampler2D heightTex;
uniform float height_scale;   // units: the height of white above black
// MODE (MODE_NONE | _PARALLAX | _OFFSET_LIMITED | _STEEP | _OCCLUSION | _RELIEF) is a #define
uniform int min_layers;       // layers of the march seen head-on
uniform int max_layers;       // layers at a grazing view
uniform vec2 stPerUnit;       // texture coordinates per unit of length along T and B

// V.z below this counts as this: the angle 89.94°. At V.z → 0 the ray runs flat and P grows without bound;
// clamped, P stays finite (at most 1000 reliefs long) and the march still ends after its layers.
const float kMinCosView = 1e-3;
// Halvings of the last layer in relief mode: 1/64 of a layer.
const int kReliefSteps = 6;

float heightLookups = 0.0;    // what this fragment's march read, for the counters and the steps view

// The relief's depth below the plane at st, a fraction of |s|. The march reads level 0, the height field
// itself: a mip level picked from screen derivatives would change the surface the ray meets.
float depthAt(vec2 st)
{
    heightLookups += 1.0;
    float h = textureLod(heightTex, st, 0.0).r;
    return height_scale < 0.0 ? h : 1.0 - h;
}

// More layers where the ray crosses more texels: min_layers head-on, max_layers at grazing.
int layerCount(float cosView)
{
    return max(1, int(round(mix(float(max_layers), float(min_layers), clamp(cosView, 0.0, 1.0)))));
}

// The layered march (steep, occlusion, relief): the ray steps down n layers of depth 1/n until it is
// below the surface; t is the first layer below, tAbove the last one above.
float marchHit(vec2 st, vec2 P, int n)
{
    float tAbove = 0.0;   // the last layer above the surface
    float t = 0.0;        // the first one on or below it
    // TODO(march) begin
    float dAbove = depthAt(st), d = dAbove;
    for (int i = 1; i <= n && t < d; ++i) {   // above the surface: one layer down
        tAbove = t;
        dAbove = d;
        t = float(i) / float(n);              // exactly 1 at the last layer, which is below every depth
        d = depthAt(st - P * t);
    }
    if (MODE == MODE_OCCLUSION && t > 0.0) {
        // the surface taken as linear between the two layers: where the ray crosses it
        float above = dAbove - tAbove;   // > 0: the ray above the surface
        float below = t - d;             // >= 0: the ray on or below it
        return mix(tAbove, t, above / (above + below));
    }
    // TODO(march) end
    if (MODE != MODE_RELIEF || t == 0.0) return t;   // t = 0: the entry point lies on the top itself
    // relief: bisection of the last layer, keeping the ray above the surface at tAbove and below it at t
    for (int k = 0; k < kReliefSteps; ++k) {
        float mid = 0.5 * (tAbove + t);
        if (mid < depthAt(st - P * mid)) tAbove = mid; else t = mid;
    }
    return 0.5 * (tAbove + t);
}

// The shifted st for the entry point st and the view V, and the ray parameter tHit of the hit (0: none).
vec2 shiftedSt(vec2 st, vec3 V, out float tHit)
{
    float vz = max(V.z, kMinCosView);
    tHit = 0.0;
    // TODO(offset) begin
    vec2 perDepth = stPerUnit * abs(height_scale) * V.xy;   // st moved per relief descended, times V.z
    vec2 P = perDepth / vz;
    // Kaneko 2001: as if the surface kept the entry point's depth, t = d(st)
    if (MODE == MODE_PARALLAX || MODE == MODE_OFFSET_LIMITED) tHit = depthAt(st);
    // Welsh 2004: the same without the division by V.z, so that the shift stays under one relief
    if (MODE == MODE_OFFSET_LIMITED) P = perDepth;
    if (MODE == MODE_STEEP || MODE == MODE_OCCLUSION || MODE == MODE_RELIEF) tHit = marchHit(st, P, layerCount(vz));
    return st - P * tHit;   // away from the eye: the deeper the hit, the farther
    // TODO(offset) end
}

// Self-shadowing: 1 where the light reaches the hit at depth tHit under stHit, 0 where the relief between
// them blocks it: a second march from the hit up toward the light L (tangent space, unit).
float lightVisibility(vec2 stHit, float tHit, vec3 L)
{
    if (L.z <= 0.0 || tHit <= 0.0) return 1.0;   // the plane faces away from the light, or the hit is on top
    float lz = max(L.z, kMinCosView);
    vec2 Q = stPerUnit * abs(height_scale) * L.xy / lz;   // st moved toward the light per relief climbed
    int n = layerCount(lz);
    int steps = max(1, int(ceil(float(n) * tHit)));
    float bias = 0.5 / float(n);   // half a layer: the hit found is only within a layer of the surface
    for (int j = 1; j < steps; ++j) {
        float t = tHit * (1.0 - float(j) / float(steps));   // the ray's depth, rising to the top
        // in units (times |s|): with height_scale = 0 nothing is ever above the ray
        if (abs(height_scale) * (t - bias - depthAt(stHit + Q * (tHit - t))) > 0.0) return 0.0;
    }
    return 1.0;
}
