#include "common/commands/figure.h"

#include "common/lesson/address.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>

#include "common/commands/headless.h"
#include "common/assets/assets.h"
#include "common/gl/errors.h"
#include "common/i18n/text.h"

namespace cglab {

nlohmann::json FigureSpec::toJson() const {
  nlohmann::json panelsJson = nlohmann::json::array();
  for (const auto& p : panels) panelsJson.push_back({{"caption", p.caption}, {"set", p.sets}});
  return {{"id", id}, {"step", step}, {"width", width}, {"height", height}, {"supersample", supersample},
          {"set", sets}, {"aov", aovs}, {"panels", panelsJson}, {"layout", layout}, {"frames", frames}, {"dt", dt}};
}

FigureSpec FigureSpec::fromJson(const nlohmann::json& j, const std::string& source) {
  FigureSpec f;
  // an int field: a JSON integer that fits (a float or a huge number would not convert to int defined)
  auto integer = [&](const char* key) {
    const nlohmann::json& v = j.at(key);
    const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= 1u << 30
                                             : v.is_number_integer() && std::abs(v.get<std::int64_t>()) <= 1 << 30;
    if (!fits)
      throw InputError(trf("%s: metadata cglab.figure: %s is not an integer; re-export the figure", source.c_str(), key));
    return int(v.get<std::int64_t>());
  };
  try {
    f.id = j.at("id"), f.step = j.at("step"), f.width = integer("width"), f.height = integer("height");
    f.supersample = integer("supersample"), f.sets = j.at("set").get<std::vector<std::string>>();
    f.aovs = j.at("aov").get<std::vector<std::string>>(), f.layout = j.at("layout");
    f.frames = integer("frames"), f.dt = j.at("dt").get<double>();
    for (const auto& p : j.at("panels")) f.panels.push_back({p.at("caption"), p.at("set").get<std::vector<std::string>>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(trf("%s: metadata cglab.figure is not a figure (%s); re-export it, or render it with --set or --size "
                         "to use its parameters only",
                         source.c_str(), e.what()));
  }
  return f;
}

FigureSpec FigureSpec::fromJsonText(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(trf("%s: metadata cglab.figure is corrupt JSON (%s); re-export it, or render it with --set or --size "
                         "to use its parameters only",
                         source.c_str(), e.what()));
  }
  return fromJson(j, source);
}

namespace {

std::vector<std::string> panelSets(const FigureSpec& f, const FigurePanel& p) {
  std::vector<std::string> s = f.sets;
  s.insert(s.end(), p.sets.begin(), p.sets.end());
  return s;
}

// One panel's colour, RGBA float at the panel size: rendered supersample× larger, then each output pixel
// the mean of its supersample² samples (a box filter).
std::vector<float> renderPanel(const FigureSpec& f, const std::vector<std::string>& sets) {
  PreparedStep s = prepare(f.step, sets);
  Headless& headless = Headless::get();  // the GL context, before any GL object
  const int n = f.supersample, w = f.width * n, h = f.height * n;
  gl::Framebuffer fb(w, h, gl::ColorFormat::Float);  // the samples are averaged before rounding
  headless.draw(*s.step, s.params, fb);
  const std::vector<float> big = fb.readColorFloat();
  gl::throwOnGlError(trf("reading back figure '%s'", f.id.c_str()));
  std::vector<float> out(size_t(f.width) * f.height * 4, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c)
        out[(size_t(y / n) * f.width + x / n) * 4 + c] += big[(size_t(y) * w + x) * 4 + c] / float(n * n);
  return out;
}

OIIO::ImageBuf asImage(const std::vector<float>& rgba, int w, int h) {
  OIIO::ImageBuf b(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::FLOAT));
  b.set_pixels(OIIO::ROI(0, w, 0, h, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, rgba.data());
  return b;
}

constexpr int kCaptionHeight = 36;

}  // namespace

void validateFigure(const FigureSpec& f) {
  const char* id = f.id.c_str();  // each message begins "figure 'ID': "
  if (f.id.empty()) throw InputError(tr("a figure has no id; add id = \"name\""));
  // the id names the file DIR/ID.png: a plain name, so that no figure writes outside DIR
  const bool plain = f.id.size() <= 128 && f.id[0] != '.' && std::all_of(f.id.begin(), f.id.end(), [](char c) {
    return std::isalnum((unsigned char)c) || c == '.' || c == '_' || c == '-';
  });
  if (!plain)
    throw InputError(trf("figure '%s': id must be a plain file name (letters, digits, . _ -, not starting with a dot, at "
                         "most 128); it names DIR/ID.png",
                         id));
  if (f.width < 1 || f.height < 1 || f.width > 8192 || f.height > 8192)
    throw InputError(trf("figure '%s': size %dx%d: each side 1..8192", id, f.width, f.height));
  if (f.supersample < 1 || f.supersample > 8) throw InputError(trf("figure '%s': supersample must be 1..8", id));
  if (f.frames < 0 || f.frames > kMaxFigureFrames)
    throw InputError(trf("figure '%s': frames must be 0..%d (0: a single render)", id, int(kMaxFigureFrames)));
  if (!(f.dt > 0) || !std::isfinite(f.dt) || f.dt > 3600)
    throw InputError(trf("figure '%s': dt must be a number of seconds in (0, 3600]", id));
  if (f.layout != "side_by_side" && f.layout != "split")
    throw InputError(trf("figure '%s': layout '%s': give side_by_side or split", id, f.layout.c_str()));
  if (f.layout == "split" && f.panels.size() != 2)
    throw InputError(trf("figure '%s': a split figure needs exactly 2 panels", id));
  if (!f.panels.empty() && (!f.aovs.empty() || f.frames > 0))
    throw InputError(trf("figure '%s': AOVs and frame sequences are for single renders, not panels", id));
  const PreparedStep s = prepare(f.step, f.sets);
  checkAovs(*s.step, f.aovs);
  for (const auto& p : f.panels) {
    prepare(f.step, panelSets(f, p));
    // OpenImageIO 2.4's render_text decodes UTF-8 wrongly (its issue #3933): CJK would come out garbled
    if (std::any_of(p.caption.begin(), p.caption.end(), [](char c) { return (unsigned char)c >= 0x80; }))
      throw InputError(trf("figure '%s': caption '%s' has non-ASCII text, which OpenImageIO 2.4 cannot draw; put Chinese "
                           "captions in the slide, keep the figure's ASCII",
                           id, p.caption.c_str()));
  }
}

void renderFigure(const FigureSpec& f, const std::string& out) {
  validateFigure(f);
  Headless::get();  // the GL context: metadata names its renderer
  const std::string figureJson = f.toJson().dump();
  if (f.panels.empty() && (f.supersample == 1 || f.frames > 0)) {
    RenderJob job{f.step, f.sets, f.width, f.height, f.aovs, out, f.frames, f.dt};
    render(job, {{"cglab.figure", figureJson}});
    return;
  }
  if (f.panels.empty()) {  // supersampled single render
    PreparedStep s = prepare(f.step, f.sets);
    Metadata meta = renderMetadata(*s.step, s.params, f.width, f.height);
    meta["cglab.figure"] = figureJson;
    writePng(out + ".png", f.width, f.height, 3, gl::quantizeRgb8(renderPanel(f, f.sets)), meta);
    return;
  }
  const bool captions = f.layout == "side_by_side" &&
                        std::any_of(f.panels.begin(), f.panels.end(), [](const auto& p) { return !p.caption.empty(); });
  const int n = int(f.panels.size());
  const int W = f.layout == "split" ? f.width : f.width * n, H = f.height + (captions ? kCaptionHeight : 0);
  OIIO::ImageBuf canvas(OIIO::ImageSpec(W, H, 4, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(canvas, {0.0f, 0.0f, 0.0f, 1.0f});
  const std::string font = resolveInput(tr("caption font"), "cjk_font");
  for (int k = 0; k < n; ++k) {
    const OIIO::ImageBuf panel = asImage(renderPanel(f, panelSets(f, f.panels[size_t(k)])), f.width, f.height);
    if (f.layout == "split") {  // panel k fills its half of the one frame
      const int x0 = k == 0 ? 0 : f.width / 2, x1 = k == 0 ? f.width / 2 : f.width;
      OIIO::ImageBufAlgo::copy(canvas, panel, OIIO::TypeUnknown, OIIO::ROI(x0, x1, 0, f.height, 0, 1, 0, 4));
    } else {
      OIIO::ImageBufAlgo::paste(canvas, k * f.width, 0, 0, 0, panel);
      if (!f.panels[size_t(k)].caption.empty())
        OIIO::ImageBufAlgo::render_text(canvas, k * f.width + f.width / 2, f.height + kCaptionHeight - 12,
                                        f.panels[size_t(k)].caption, 20, font, {1.0f, 1.0f, 1.0f, 1.0f},
                                        OIIO::ImageBufAlgo::TextAlignX::Center);
    }
  }
  if (f.layout == "split")  // the divider, two pixels of white
    OIIO::ImageBufAlgo::fill(canvas, {1.0f, 1.0f, 1.0f, 1.0f}, OIIO::ROI(f.width / 2 - 1, f.width / 2 + 1, 0, f.height, 0, 1, 0, 4));
  std::vector<float> rgba(size_t(W) * H * 4);
  canvas.get_pixels(OIIO::ROI(0, W, 0, H, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, rgba.data());
  const PreparedStep s = prepare(f.step, f.sets);
  Metadata meta = renderMetadata(*s.step, s.params, W, H);
  meta["cglab.figure"] = figureJson;
  writePng(out + ".png", W, H, 3, gl::quantizeRgb8(rgba), meta);
}

std::string figureAddress(const FigureSpec& f) {
  const std::unique_ptr<Step> step = makeStep(f.step);
  std::vector<std::pair<std::string, std::string>> values;
  std::vector<std::string> sets = f.sets;
  if (!f.panels.empty()) sets.insert(sets.end(), f.panels.front().sets.begin(), f.panels.front().sets.end());
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq != std::string::npos) values.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return formatAddress(step->info().id, ParamSet(step->params()), values);
}

}  // namespace cglab
