// A colour ramp for a non-negative quantity in a debug view: black at 0, red at 1, yellow at 10, white at
// 100 (in the view's unit: 1 % of the relief, 1°, one height lookup, one texel).
vec4 errorColour(float e)
{
    return vec4(clamp(e, 0.0, 1.0), clamp(log(max(e, 1.0)) / log(10.0), 0.0, 1.0),
                clamp(log(max(e / 10.0, 1.0)) / log(10.0), 0.0, 1.0), 1.0);
}
