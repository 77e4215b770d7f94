// Per-frame event counters the framework zeroes before a frame and reads after it (Counters in C++):
// a shader counts what the panel should show, e.g. how many fragments took a fallback.
layout(std430, binding = 0) buffer FrameCounters { uint frameCounters[8]; };

void countEvent(int k) { atomicAdd(frameCounters[k], 1u); }
