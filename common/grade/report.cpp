#include "common/grade/report.h"

#include <cmath>

#include "common/i18n/text.h"

namespace cglab::grade {

namespace {

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); !from.empty() && at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

}  // namespace

double round2(double x) { return std::round(x * 100) / 100; }

std::string PathNames::operator()(std::string s) const {
  for (const auto& [from, to] : map) replaceAll(s, from, to);
  return s;
}

std::string describe(const Comparison& c, const GradeTest& t) {
  const Thresholds& l = t.limits;
  std::string s;
  if (t.normal) {
    s += trf("  normals: %.2f %% of the %.0f covered pixels fail (full credit up to %.3g %%, none from %.3g %%)",
             100 * c.normalShare(), double(c.pixels), 100 * l.fullShare, 100 * l.zeroShare) + "\n";
    if (c.bent)
      s += trf("    %.0f more than %.3g° from the reference's direction (mean %.3g°, max %.3g°)", double(c.bent),
               l.maxAngleDeg, c.meanAngleDeg, c.maxAngleDeg) + "\n";
    if (c.nonUnit)
      s += trf("    %.0f of the wrong length: yours is %.4g to %.4g long, the reference's 1: normalize N",
               double(c.nonUnit), c.minLength, c.maxLength) + "\n";
    if (c.nonFinite)
      s += trf("    %.0f NaN or infinite: guard normalize() against zero-length vectors (safeNormalize in common/safe.glsl)",
               double(c.nonFinite)) + "\n";
    if (c.silhouette)
      s += trf("    %.0f covered in only one of the two renders: the outline moved (check the vertex positions)",
               double(c.silhouette)) + "\n";
  }
  if (t.color)
    s += trf("  colour: %.2f %% of the covered pixels off by more than %.1f/255; PSNR %.1f dB "
             "(full credit from %.3g dB, none at %.3g dB)",
             100 * c.colorShare(), l.levels + 0.5, c.psnr, l.fullPsnr, l.zeroPsnr) + "\n";
  return s;
}

nlohmann::json metricsJson(const Comparison& c) {
  return {{"pixels", c.pixels},           {"normal_fail_share", c.normalShare()}, {"color_fail_share", c.colorShare()},
          {"psnr_db", c.psnr},            {"mean_angle_deg", c.meanAngleDeg},     {"max_angle_deg", c.maxAngleDeg},
          {"min_length", c.minLength},    {"max_length", c.maxLength},            {"silhouette", c.silhouette},
          {"non_finite", c.nonFinite},    {"non_unit", c.nonUnit},                {"bent", c.bent}};
}

nlohmann::json gradescopeJson(const GradeResult& r) {
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& t : r.tests) {
    nlohmann::json sets = nlohmann::json::array();
    for (const auto& s : t.sets) {
      nlohmann::json m = s.metrics;
      m["set"] = s.set, m["credit"] = s.credit;
      sets.push_back(m);
    }
    tests.push_back({{"name", t.name},
                     {"score", t.score},
                     {"max_score", t.maxScore},
                     {"status", t.passed() ? "passed" : "failed"},
                     {"output", t.output},
                     {"visibility", "visible"},
                     {"extra_data", {{"id", t.id}, {"seconds", t.seconds}, {"diff_image", t.diffImage}, {"sets", sets}}}});
  }
  return {{"score", r.score},
          {"execution_time", round2(r.seconds)},
          {"output", r.output},
          {"visibility", "visible"},
          {"stdout_visibility", "hidden"},
          {"tests", tests},
          {"extra_data", {{"assignment", r.assignment}, {"max_score", r.maxScore}, {"internal_error", r.internalError},
                          {"binary", r.binary}}}};
}

std::string reportText(const GradeResult& r) {
  std::string s = r.output;
  for (const auto& t : r.tests)
    s += "\n== " + t.name + ": " + format("%.4g / %.4g", t.score, t.maxScore) + tr(t.passed() ? " (passed)" : " (lost credit)") +
         " ==\n" + t.output;
  return s;
}

}  // namespace cglab::grade
