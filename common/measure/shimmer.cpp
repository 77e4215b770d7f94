#include "common/measure/shimmer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>


namespace cglab {


std::vector<float> displayed(const std::vector<float>& rgba, int w, int h, int factor) {
  const int ow = w / factor, oh = h / factor;
  std::vector<float> rgb(size_t(ow) * oh * 3, 0.0f);
  const double weight = 1.0 / (double(factor) * factor);
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x)
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int sy = 0; sy < factor; ++sy)
          for (int sx = 0; sx < factor; ++sx) {
            const float v = rgba[(size_t(y * factor + sy) * w + size_t(x * factor + sx)) * 4 + c];
            sum += std::isnan(v) ? 0.0 : std::clamp(double(v), 0.0, 1.0);
          }
        rgb[(size_t(y) * ow + x) * 3 + c] = float(sum * weight);
      }
  return rgb;
}

namespace {
double luminance(const float* rgb) { return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]; }
}  // namespace

double meanLuminance(const std::vector<float>& rgb) {
  double sum = 0;
  for (size_t k = 0; k + 2 < rgb.size(); k += 3) sum += luminance(&rgb[k]);
  return rgb.empty() ? 0 : sum / double(rgb.size() / 3);
}

double psnr(const std::vector<float>& rgb, const std::vector<float>& reference) {
  double se = 0;
  for (size_t k = 0; k < rgb.size(); ++k) se += (double(rgb[k]) - reference[k]) * (double(rgb[k]) - reference[k]);
  const double mse = se / double(std::max<size_t>(rgb.size(), 1));
  return mse > 1e-10 ? -10 * std::log10(mse) : 100;
}

double flicker(const Sequence& s) {
  double sum = 0;
  size_t n = 0;
  for (size_t t = 1; t < s.frames.size(); ++t)
    for (size_t k = 0; k + 2 < s.frames[t].size(); k += 3, ++n)
      sum += std::abs(luminance(&s.frames[t][k]) - luminance(&s.frames[t - 1][k]));
  return n ? sum / double(n) : 0;
}

Sequence renderSequence(const RenderColor& render, ParamSet p, const SequenceSpec& spec, int factor) {
  Sequence s{spec.w, spec.h, {}};
  const double t0 = p.f("time");
  for (int frame = 0; frame < spec.frames; ++frame) {
    p.setValue("time", {t0 + frame * spec.dt, 0, 0});
    s.frames.push_back(displayed(render(p, spec.w * factor, spec.h * factor), spec.w * factor, spec.h * factor, factor));
  }
  return s;
}

SequenceError compare(const Sequence& test, const Sequence& reference) {
  SequenceError e;
  e.flicker = flicker(test);
  e.referenceFlicker = flicker(reference);
  double sum = 0, lum = 0, refLum = 0;
  e.psnrMin = 100;
  for (size_t t = 0; t < test.frames.size(); ++t) {
    const double db = psnr(test.frames[t], reference.frames[t]);
    sum += db, e.psnrMin = std::min(e.psnrMin, db);
    lum += meanLuminance(test.frames[t]), refLum += meanLuminance(reference.frames[t]);
  }
  e.psnrMean = test.frames.empty() ? 100 : sum / double(test.frames.size());
  e.biasPercent = refLum > 0 ? 100 * (lum / refLum - 1) : 0;
  return e;
}

std::vector<SweepRow> shimmerSweep(const RenderColor& render, ParamSet p, const std::vector<std::string>& common,
                                   const std::string& param, const std::vector<std::string>& values,
                                   const std::vector<std::string>& reference, const SequenceSpec& spec) {
  for (const auto& a : common) p.set(a);
  ParamSet ref = p;
  for (const auto& a : reference) ref.set(a);
  const Sequence refSeq = renderSequence(render, ref, spec, spec.supersample);
  std::vector<SweepRow> rows;
  for (const auto& v : values) {
    p.set(param, v);
    render(p, spec.w, spec.h);  // untimed: loads the value's textures and programs
    const auto t0 = std::chrono::steady_clock::now();
    const Sequence seq = renderSequence(render, p, spec);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    rows.push_back({v, compare(seq, refSeq), ms / std::max(spec.frames, 1)});
  }
  return rows;
}

}  // namespace cglab
