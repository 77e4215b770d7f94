// Shimmer of a rendered sequence against a supersampled reference sequence (step 10.4): how much the
// image flickers from frame to frame, how far each frame is from the reference (PSNR) and how much brighter
// or darker it is on average. Frames are as displayed: RGB, each sample clamped to [0, 1] as an 8-bit
// framebuffer stores it, so the supersampled reference is the resolve of a clamped framebuffer.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/params/params.h"

namespace cglab {

// A frame's colour as Framebuffer::readColorFloat returns it (RGBA32F, top row first) for parameters p.
using RenderColor = std::function<std::vector<float>(const ParamSet& p, int w, int h)>;

// The RGBA32F samples as displayed RGB: clamped to [0, 1] (NaN as 0, as readColor), then averaged over
// factor×factor blocks (a box filter, the resolve of factor² samples a pixel). w, h: the samples' size.
std::vector<float> displayed(const std::vector<float>& rgba, int w, int h, int factor = 1);

// Rec. 709 luminance (no gamma: the lecture's shaders write the framebuffer as is).
double meanLuminance(const std::vector<float>& rgb);
// 10·log10(1 / MSE) over the RGB values (peak 1), capped at 100 dB for identical images.
double psnr(const std::vector<float>& rgb, const std::vector<float>& reference);

struct Sequence {
  int w = 0, h = 0;
  std::vector<std::vector<float>> frames;  // displayed RGB
};
// Mean over pixels and frame pairs of |Y_t − Y_{t−1}| (0 for fewer than two frames).
double flicker(const Sequence& s);

struct SequenceSpec {
  int w = 160, h = 90;  // the compared frames' size
  int frames = 12;      // the step's `time` advancing by dt from the parameters' value
  double dt = 1.0 / 30;
  int supersample = 8;  // the reference: factor² samples a pixel, box-filtered
};
// Renders spec.frames frames of p (at `factor` times the size, resolved by box filter).
Sequence renderSequence(const RenderColor& render, ParamSet p, const SequenceSpec& spec, int factor = 1);

struct SequenceError {
  double flicker = 0, referenceFlicker = 0;
  double psnrMean = 0, psnrMin = 0;  // dB, of each frame against its reference frame
  double biasPercent = 0;            // mean luminance against the reference's, in %
  // flicker as a ratio to the reference's; 0 when the reference does not move at all
  double flickerRatio() const { return referenceFlicker > 0 ? flicker / referenceFlicker : 0; }
};
SequenceError compare(const Sequence& test, const Sequence& reference);

struct SweepRow {
  std::string value;
  SequenceError error;
  double msPerFrame = 0;  // wall time of one render call at spec's size, read-back included, after one untimed
};
// For each value of `param`, its sequence against one reference sequence: p with `common` and
// `reference` assignments, rendered spec.supersample times larger and box-filtered.
std::vector<SweepRow> shimmerSweep(const RenderColor& render, ParamSet p, const std::vector<std::string>& common,
                                   const std::string& param, const std::vector<std::string>& values,
                                   const std::vector<std::string>& reference, const SequenceSpec& spec);

}  // namespace cglab
