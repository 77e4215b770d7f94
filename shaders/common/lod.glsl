// The mip level a texture lookup reads, on every tier. GLSL 4.00's textureQueryLod where the tier has it;
// OpenGL ES 3.0 has none, and there the level comes from the screen derivatives of the texel coordinates, the
// GL spec's own level of detail, λ = log2(max(|∂(uv·size)/∂x|, |∂(uv·size)/∂y|)), clamped to the chain (the
// spec leaves its exact approximation to the implementation). textureQueryLevels is GLSL 4.30's; without it a
// full chain is assumed, floor(log2(largest side)) + 1 levels.
float mipLevels(sampler2D s)
{
#if CGLAB_TEXTURE_QUERY_LEVELS
    return float(textureQueryLevels(s));
#else
    ivec2 size = textureSize(s, 0);
    return floor(log2(float(max(size.x, size.y)))) + 1.0;
#endif
}

// The level a lookup with the sampler's filter reads: `mipmapped` false for a texture without a mip chain
// (level 0), `anisotropy` the sampler's degree (1: none). textureQueryLod takes both from the sampler; the
// derivative fallback is told them. With anisotropic filtering (EXT_texture_filter_anisotropic) N =
// min(ceil(Pmax / Pmin), anisotropy) samples go along the footprint's major axis Pmax, each of it read at
// λ = log2(Pmax / N) (on ES 3.0 at the default view of 10.4 the plain λ read 5.03 levels where 4.5 read 3.22).
float mipLevel(sampler2D s, vec2 uv, bool mipmapped, float anisotropy)
{
#if CGLAB_TEXTURE_QUERY_LOD
    return textureQueryLod(s, uv).x;
#else
    vec2 size = vec2(textureSize(s, 0));
    float px = length(dFdx(uv) * size), py = length(dFdy(uv) * size);
    float pMax = max(px, py), pMin = min(px, py);
    float n = clamp(ceil(pMax / max(pMin, 1e-30)), 1.0, anisotropy);
    return mipmapped ? clamp(log2(pMax / n), 0.0, mipLevels(s) - 1.0) : 0.0;
#endif
}

float mipLevel(sampler2D s, vec2 uv) { return mipLevel(s, uv, true, 1.0); }
