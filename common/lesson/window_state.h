// What the window remembers across runs: each step's values that differ from its defaults, in a TOML file in the user's config folder. Quitting keeps the work; 恢复默认值 (reset to defaults) and
// `cglab run --fresh` start clean; runs with --frames or --screenshot (tests, benches, figures) neither read nor
// write it.
#pragma once

#include <string>
#include <vector>

#include "common/lesson/step.h"

namespace cglab {

// $CGLAB_STATE where set (off, or empty: no state file; the test suite sets off), else
// ${XDG_CONFIG_HOME:-$HOME/.config}/cglab/window.toml; "" where there is no home folder.
std::string windowStatePath();

// Sets each step's remembered values into `params` (parallel to `infos`). A value that no longer applies (a
// parameter gone, a file deleted) keeps its default and is named in the returned lines, as is a file that
// cannot be read at all: the window starts anyway.
std::vector<std::string> loadWindowState(const std::string& path, const std::vector<StepInfo>& infos,
                                         std::vector<ParamSet>& params);
// Writes every step's values that differ from the defaults, atomically; a step at its defaults has no table.
void saveWindowState(const std::string& path, const std::vector<StepInfo>& infos, const std::vector<ParamSet>& params);

}  // namespace cglab
