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

float mipLevel(sampler2D s, vec2 uv)
{
#if CGLAB_TEXTURE_QUERY_LOD
    return textureQueryLod(s, uv).x;
#else
    vec2 size = vec2(textureSize(s, 0));
    vec2 dx = dFdx(uv) * size, dy = dFdy(uv) * size;
    return clamp(0.5 * log2(max(dot(dx, dx), dot(dy, dy))), 0.0, mipLevels(s) - 1.0);
#endif
}
