// Per-frame counters a step declares (CounterDecl in common/lesson/step.h), which the framework numbers as
// COUNT_<NAME>, zeroes before a measured frame and decodes after it: a shader counts what the panel shows,
// e.g. how many fragments took a fallback. Only measured frames count (MEASURE 1); in every other frame
// these functions are empty and the compiler drops whatever only feeds them, so a frame nobody measures
// pays nothing: one atomicAdd per fragment, every thread on one address, costs 10.1's frame +2-3 ms.
//
// Two ways to count, one set of calls (docs/architecture.md, "GL tiers"):
// - with GL 4.3's storage buffers (CGLAB_STORAGE_BUFFERS): atomics into one buffer, every fragment shaded
//   and every stage counted;
// - without them (GL 4.1, OpenGL ES 3.0): per pixel. A fragment adds up its own counts and writes them as
//   its second colour output into a float target the framework sums on the CPU, four counters a pass
//   (COUNT_GROUP picks which). Only the fragment left visible in a pixel is counted, and only the fragment
//   stage counts (a tessellation counter reads as not counted there).
#ifndef COUNTERS_GLSL   // once: the framework includes it first in every stage of a pass counting per pixel
#define COUNTERS_GLSL
const bool MEASURING = MEASURE != 0;
#if MEASURE && CGLAB_STORAGE_BUFFERS
layout(std430, binding = 0) buffer FrameCounters { uint frameCounters[16]; };

void countEvent(int k) { atomicAdd(frameCounters[k], 1u); }

// x >= 0 or NaN: non-negative floats order like their bit patterns, so atomicMax keeps the largest, and a
// NaN (bits above +inf's) wins and reaches the panel.
void countMax(int k, float x) { atomicMax(frameCounters[k], floatBitsToUint(x)); }

// frameCounters[k] + 2^32·frameCounters[k+1] += x·2^32 for x >= 0: a 64-bit fixed-point sum from 32-bit
// atomics, exact to 2^-32 per term, up to 2^32 in all.
void countSum(int k, float x)
{
    uint high = uint(floor(x));
    uint low = uint(min(fract(x) * 4294967296.0, 4294967040.0));
    uint before = atomicAdd(frameCounters[k], low);
    if (before + low < before) high += 1u;   // the low word wrapped: carry
    if (high != 0u) atomicAdd(frameCounters[k + 1], high);
}
#elif MEASURE && CGLAB_FRAGMENT
layout(location = 1) out vec4 pixelCountsOut;
vec4 pixelCounts = vec4(0.0);   // counter k of this pass's group in component k mod 4

bool inGroup(int k) { return k / 4 == COUNT_GROUP; }
void countEvent(int k) { if (inGroup(k)) pixelCounts[k % 4] += 1.0; }
void countSum(int k, float x) { if (inGroup(k)) pixelCounts[k % 4] += x; }
// the largest, and a NaN once seen stays (x > NaN is false), so a NaN is never hidden here either
void countMax(int k, float x)
{
    if (inGroup(k) && (isnan(x) || x > pixelCounts[k % 4])) pixelCounts[k % 4] = x;
}

// The step's main() runs first, then its counts are written, whichever way it returned: the step's
// `void main(void)` below this file is renamed by the #define.
void countedMain(void);
void main(void)
{
    countedMain();
    pixelCountsOut = pixelCounts;
}
#define main countedMain
#else
void countEvent(int k) {}
void countMax(int k, float x) {}
void countSum(int k, float x) {}
#endif
#endif
