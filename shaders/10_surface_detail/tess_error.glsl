// The tessellation's screen-space error. The CPU measured on this map how much height error a grid of
// vertices k texels apart makes (tableSpacing ascending, tableError in map units); one unit of height at
// eye distance d covers focalPx / d pixels. Needs height_scale and mv_matrix declared.
const int TABLE_SIZE = 48;
uniform float tableSpacing[TABLE_SIZE];
uniform float tableError[TABLE_SIZE];
uniform int tableEntries;
uniform float focalPx;       // pixels per unit at distance 1: (viewport height / 2) / tan(fov / 2)
uniform float pixel_error;   // the screen-space error allowed

// The widest vertex spacing in texels whose height error stays within pixel_error pixels at distance d.
float allowedSpacing(float d)
{
    float s = abs(height_scale);
    float allowed = s > 0.0 ? pixel_error * d / (focalPx * s) : 3.0e38;   // map units
    float k = tableSpacing[0];
    for (int i = 0; i < tableEntries; ++i)
        if (tableError[i] <= allowed) k = max(k, tableSpacing[i]);
    return k;
}

// The mip level a tessellated vertex samples: the level of that spacing, a function of its position
// only, so that the patches on either side of an edge displace its vertices alike (no cracks).
float lodAt(vec3 P)
{
    return log2(allowedSpacing(length((mv_matrix * vec4(P, 1.0)).xyz)));
}
