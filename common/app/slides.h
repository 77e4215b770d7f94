// `cglab slides`: exports the figures, then builds slides/chapter10.md into a self-contained HTML deck
// with Marp CLI (npm @marp-team/marp-cli, installed on first use into the build tree), and a PDF when
// Chromium is installed. The deck's source names code and figures; the build puts the real ones in:
//   <!-- code: shaders/10_surface_detail/procedural_bump.frag "N.x =" "N.z =" -->   those lines, fenced
//   ![caption](figure:10.1_bump_torus)                                     the exported figure, inlined
//   ![caption](plot:10.1_flip_share_vs_a)                                  a plot of slides/plots.py
#pragma once

#include <string>
#include <vector>

namespace cglab {

// The deck's markdown with every code include and figure reference resolved against the source tree and
// `figureDir`; throws InputError naming the slide line and the missing file, figure or anchor.
// `figureIds` lists the figures the manifest defines.
// Plots are looked for in `plotDir` (inlined) or, without inlining, must be series slides/plots.py draws.
std::string resolveDeck(const std::string& deckPath, const std::string& figureDir, const std::string& plotDir,
                        const std::vector<std::string>& figureIds, bool inlineFigures);

int runSlides(const std::string& outDir);

}  // namespace cglab
