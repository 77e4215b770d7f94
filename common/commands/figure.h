// A figure of the lecture: one step rendered with its parameters, optionally supersampled, or several
// panels side by side with a caption under each, or two panels sharing one frame split at a divider.
// A figure is described by one entry of slides/figures.toml; the PNG carries that entry (metadata
// cglab.figure), so `render --from FIG.png` re-renders it exactly.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cglab {

struct FigurePanel {
  std::string caption;
  std::vector<std::string> sets;  // on top of the figure's own
};

struct FigureSpec {
  std::string id, step;
  int width = 640, height = 480;  // of each panel
  int supersample = 1;            // render at N× and box-filter down (colour only)
  std::vector<std::string> sets, aovs;
  std::vector<FigurePanel> panels;  // none: the figure is a single render
  std::string layout = "side_by_side";  // or "split": left half of panel 1, right half of panel 2
  int frames = 0;                   // > 0: a numbered sequence (single render only)
  double dt = 1.0 / 30;
  nlohmann::json toJson() const;
  // Throws InputError naming `source` (the PNG) when the JSON is not a figure (corrupt metadata).
  static FigureSpec fromJson(const nlohmann::json& j, const std::string& source = "the figure");
  static FigureSpec fromJsonText(const std::string& text, const std::string& source);
};

// The browser page's address of a figure (common/lesson/address.h): its step and the values its first panel
// shows that differ from the step's defaults, "#10.1?a=0.5" (`cglab render --from F --link`, the deck's links).
std::string figureAddress(const FigureSpec& f);

// A figure's sequence is for a slide's filmstrip or film: 600 frames are 20 s at 30 fps.
constexpr int kMaxFigureFrames = 600;

// Checks everything that can be wrong before rendering (InputError naming the figure and what to fix).
void validateFigure(const FigureSpec& f);
// The figures of a TOML manifest (common/commands/export.cpp). An entry's error names the manifest line; with
// `errors` the bad entries are collected there and the good ones returned, else the first error throws.
std::vector<FigureSpec> readManifest(const std::string& manifest, std::vector<std::string>* errors = nullptr);
// The same from the manifest's text; `manifest` names it in messages.
std::vector<FigureSpec> readManifestText(const std::string& text, const std::string& manifest,
                                         std::vector<std::string>* errors = nullptr);
// Renders the figure to OUT.png (+ OUT.<aov>.exr, or OUT.0000.png ... for sequences).
void renderFigure(const FigureSpec& f, const std::string& out);

}  // namespace cglab
