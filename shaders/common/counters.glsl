// Per-frame counters a step declares (CounterDecl in common/app/step.h), which the framework numbers as
// COUNT_<NAME>, zeroes before a measured frame and decodes after it: a shader counts what the panel shows,
// e.g. how many fragments took a fallback. Only measured frames count (MEASURE 1); in every other frame
// these functions are empty and the compiler drops whatever only feeds them, so a frame nobody measures
// pays nothing: one atomicAdd per fragment, every thread on one address, costs 10.1's frame +2-3 ms.
const bool MEASURING = MEASURE != 0;
#if MEASURE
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
#else
void countEvent(int k) {}
void countMax(int k, float x) {}
void countSum(int k, float x) {}
#endif
