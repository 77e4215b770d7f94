// normalize() where float32 can do it, a fallback where it cannot. On llvmpipe normalize(vec3(0)) is NaN,
// a largest component below ~1e-19 gives inf and above ~1e19 gives 0 (docs/architecture.md); between 1e-18 and
// 1e18 the squares stay normal floats, and there safeNormalize is exactly normalize.
bool normalizable(vec3 v)
{
    float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    return !any(isnan(v)) && m > 1e-18 && m < 1e18;
}

vec3 safeNormalize(vec3 v, vec3 fallback)
{
    return normalizable(v) ? normalize(v) : fallback;
}

// A unit vector perpendicular to the unit vector n (a tangent where no tangent is defined).
vec3 anyPerpendicular(vec3 n)
{
    return normalize(abs(n.x) < 0.9 ? cross(n, vec3(1.0, 0.0, 0.0)) : cross(n, vec3(0.0, 1.0, 0.0)));
}
