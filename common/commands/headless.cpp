#include "common/commands/headless.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/commands/image_files.h"
#include "common/gl/errors.h"
#include "common/i18n/text.h"
#include "common/os/atomic_file.h"
#include "common/gl/tier.h"

namespace cglab {

namespace fs = std::filesystem;

PreparedStep prepare(const std::string& stepName, const std::vector<std::string>& sets) {
  PreparedStep s{makeStep(stepName), {}};
  s.params = ParamSet(s.step->params());
  for (const auto& a : sets) s.params.set(a);
  return s;
}

Metadata renderMetadata(const Step& step, const ParamSet& p, int w, int h) {
  Metadata m{{"cglab.step", step.info().id},
             {"cglab.size", std::to_string(w) + "x" + std::to_string(h)},
             {"cglab.renderer", gl::rendererString()},
             {"cglab.gl", gl::tierName(gl::capabilities().tier)},  // the tier that drew it (common/gl/tier.h)
             {"cglab.version", CGLAB_VERSION},
             {"Software", std::string("CG Lab ") + CGLAB_VERSION}};
  for (const auto& [k, v] : p.texts()) m["cglab.param." + k] = v;
  return m;
}

RenderJob jobFromMetadata(const Metadata& m) {
  auto step = m.find("cglab.step"), size = m.find("cglab.size");
  if (step == m.end() || size == m.end())
    throw InputError(tr("the image carries no CG Lab metadata (cglab.step, cglab.size); use a PNG written by cglab render"));
  RenderJob job;
  job.step = step->second;
  if (std::sscanf(size->second.c_str(), "%dx%d", &job.width, &job.height) != 2)
    throw InputError(trf("metadata cglab.size '%s' is not WxH", size->second.c_str()));
  const std::string prefix = "cglab.param.";
  for (const auto& [k, v] : m)
    if (k.rfind(prefix, 0) == 0) job.sets.push_back(k.substr(prefix.size()) + "=" + v);
  return job;
}

Headless& Headless::get() {
  static Headless h;
  return h;
}

Headless::Headless() : renderer_(std::make_unique<Renderer>()) { gl::clearGlErrors(); }

FrameStats Headless::draw(Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m) {
  FrameStats s = renderer_->drawFrame(step, p, fb, m);
  if (!s.errors.empty()) {
    std::string first = s.errors.front().substr(0, s.errors.front().find('\n'));
    throw InputError(trf("shader does not compile: %s; fix the shader (cglab run shows the whole log)", first.c_str()));
  }
  gl::throwOnGlError(trf("the colour pass of step %s at %dx%d", step.info().id.c_str(), fb.width(), fb.height()));
  return s;
}

RenderColor headlessColor(const std::string& stepName) {
  std::shared_ptr<Step> step = makeStep(stepName);
  auto fbs = std::make_shared<std::map<std::pair<int, int>, std::unique_ptr<gl::Framebuffer>>>();
  return [step, fbs](const ParamSet& p, int w, int h) {
    Headless& headless = Headless::get();  // the GL context, before any GL object
    auto& fb = (*fbs)[{w, h}];
    if (!fb) fb = std::make_unique<gl::Framebuffer>(w, h, gl::ColorFormat::Float);  // flicker in float
    headless.draw(*step, p, *fb);
    return fb->readColorFloat();
  };
}

void removeFiles(const std::vector<std::string>& files) {
  for (const auto& f : files) {
    std::error_code ec;
    fs::remove(f, ec);
  }
}

namespace {

std::string countersJson(const Step& step, const ParamSet& p, const Measured& m) {
  nlohmann::ordered_json counters = nlohmann::ordered_json::object(), notes = nlohmann::ordered_json::array();
  for (const CounterDecl& d : step.counters()) {
    const char* kinds[] = {"events", "sum", "max"};
    nlohmann::ordered_json v;  // null: not counted
    if (m.counted(d.name) && d.kind == CounterDecl::Events) v = m.events(d.name);
    else if (m.counted(d.name)) v = d.kind == CounterDecl::Sum ? m.sum(d.name) : m.max(d.name);
    if (v.is_number_float() && std::isnan(v.get<double>())) v = "nan";  // JSON has no NaN
    counters[d.name] = {{"kind", kinds[d.kind]}, {"value", v}, {"meaning", d.meaning}};
  }
  for (const Note& n : step.notes(p, m)) notes.push_back({n.label, n.text});
  const nlohmann::ordered_json j = {{"gl", gl::tierName(gl::capabilities().tier)},
                                    {"counting", countingName(m.countedBy())},
                                    {"counters", counters},
                                    {"notes", notes}};
  return j.dump(2) + "\n";
}

}  // namespace

std::vector<std::string> render(const RenderJob& job, const Metadata& extra) {
  // everything that can be wrong with the input is checked before anything is drawn or written
  PreparedStep s = prepare(job.step, job.sets);
  checkAovs(*s.step, job.aovs);
  if (job.out.empty()) throw InputError(tr("render: no output given; add -o PATH (writes PATH.png)"));
  const fs::path base(job.out);
  if (base.has_parent_path() && !fs::is_directory(base.parent_path()))
    throw InputError(trf("-o %s: folder '%s' does not exist; create it", job.out.c_str(), base.parent_path().c_str()));
  if (job.width < 1 || job.height < 1 || job.width > 16384 || job.height > 16384)
    throw InputError(trf("--size %dx%d: each side must be 1..16384", job.width, job.height));
  if (job.frames > 0 && !s.params.has("time"))
    throw InputError(trf("--frames: step %s has no time parameter, so every frame would be the same; drop --frames",
                         s.step->info().id.c_str()));
  if (!(job.dt > 0) || !std::isfinite(job.dt)) throw InputError(tr("--dt must be a positive number of seconds"));
  if (job.counters && job.frames > 0) throw InputError(tr("--counters measures one frame: drop --frames, or --counters"));
  const double t0 = job.frames > 0 ? s.params.f("time") : 0;
  auto timeOf = [&](int frame) { return t0 + frame * job.dt; };
  if (job.frames > 0) {  // times grow with the frame: the last frame's is the one that can leave the range
    ParamSet last = s.params;
    try {
      last.setValue("time", {timeOf(job.frames - 1), 0, 0});
    } catch (const InputError& e) {
      const ParamDecl& d = s.params.decl("time");
      throw InputError(trf("--frames %d --dt %g: the last frame's time %g s is outside time %s; render fewer frames, a "
                           "smaller --dt or an earlier time",
                           job.frames, job.dt, timeOf(job.frames - 1), d.rangeText().c_str()));
    }
  }
  Headless& h = Headless::get();
  gl::Framebuffer fb(job.width, job.height);
  std::vector<std::string> written;
  try {
    for (int frame = 0; frame < std::max(job.frames, 1); ++frame) {
      std::string out = job.out;
      if (job.frames > 0) {
        char num[16];
        std::snprintf(num, sizeof num, ".%04d", frame);  // sequenceFrame's numbering (common/commands/sequence.h)
        out += num;
        s.params.setValue("time", {timeOf(frame), 0, 0});
      }
      // throws on a shader or GL error before this frame's files exist
      const FrameStats stats = h.draw(*s.step, s.params, fb, job.counters ? Measure::Now : Measure::None);
      const auto rgb = fb.readColor();
      std::vector<std::pair<std::string, std::vector<float>>> aovs;
      for (const auto& a : job.aovs) aovs.emplace_back(a, h.renderer().renderAov(*s.step, s.params, fb, a));
      gl::throwOnGlError(trf("the AOV passes and read-backs of step %s", s.step->info().id.c_str()));
      for (const auto& [name, data] : aovs) {
        written.push_back(out + "." + name + ".exr");
        writeExr(written.back(), job.width, job.height, data);
      }
      if (job.counters) {
        written.push_back(out + ".counters.json");
        writeTextAtomically(written.back(), countersJson(*s.step, s.params, stats.measured.value().counters));
      }
      Metadata meta = renderMetadata(*s.step, s.params, job.width, job.height);
      meta.insert(extra.begin(), extra.end());
      written.push_back(out + ".png");
      writePng(written.back(), job.width, job.height, 3, rgb, meta);
    }
  } catch (...) {
    removeFiles(written);
    throw;
  }
  return written;
}

}  // namespace cglab
