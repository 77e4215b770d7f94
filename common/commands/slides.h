// `cglab slides`: exports the figures, then builds slides/chapter10.md into a self-contained HTML deck
// with Marp CLI (npm @marp-team/marp-cli, installed on first use into the build tree), and a PDF when
// Chromium is installed. The deck's source names code and figures; the build puts the real ones in:
//   <!-- code: shaders/10_surface_detail/procedural_bump.frag "N.x =" "N.z =" -->   those lines, fenced
//   ![caption](figure:10.1_bump_torus)                                     the exported figure, inlined
//   ![caption](plot:10.1_flip_share_vs_a)                                  a plot of slides/plots.py
//   ![caption](animation:10.4_shimmer_sequence)                            a sequence figure, as a GIF
//   {{10.4_mip_bias[mip=toksvig].bias_percent:%.1f}}                       a number a bench recorded
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace cglab {

// The deck's markdown with every code include and figure reference resolved against the source tree and
// `figureDir`; throws InputError naming the slide line and the missing file, figure or anchor.
// `figureIds` lists the figures the manifest defines.
// Plots are looked for in `plotDir` (inlined) or, without inlining, must be series slides/plots.py draws.
// A measured number, {{10.4_mip_bias[mip=toksvig].bias_percent:%.1f}}, is printed from `measured` (what
// `cglab bench -o FILE` recorded); without it the placeholder stays, its form checked.
// `liveLinks`: figure id -> the address of the browser's page that shows it live; each such figure is a link
// to it (clicked in the HTML deck; the PDF keeps the still figure, its link invisible).
std::string resolveDeck(const std::string& deckPath, const std::string& figureDir, const std::string& plotDir,
                        const std::vector<std::string>& figureIds, bool inlineFigures,
                        const nlohmann::json* measured = nullptr, const std::map<std::string, std::string>& liveLinks = {});

// Fails (InputError, exit 2) when no font has Chinese glyphs or Chromium is missing: the deck would be
// boxes, or could not be checked.
void requireDeckTools();
// Marp's HTML and PDF (with the speaker notes as PDF notes) of a resolved deck. Before either is written,
// every slide is laid out in headless Chromium: one whose content runs past the slide fails the build, named
// by number and heading, and so does Chinese drawn as boxes (InputError).
void buildDeck(const std::string& md, const std::string& html, const std::string& pdf);

// `site`: the browser's site the figures link to (`cglab web -o OUT/web` puts it beside the deck)
int runSlides(const std::string& outDir, const std::string& site = "web/index.html");

}  // namespace cglab
