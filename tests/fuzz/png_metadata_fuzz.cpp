// Fuzzes what `render --from` makes of a PNG's text metadata (common/commands/headless.h, figure.h): the
// cglab.* entries back to a render job and its parameters, cglab.figure back to a figure. The input is
// KEY=VALUE lines (a value's "\n" written as "\\n"); any input gives a job or an InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "common/commands/figure.h"
#include "common/commands/headless.h"
#include "common/params/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  cglab::Metadata meta;
  for (std::string line; std::getline(in, line);) {
    const size_t eq = line.find('=');
    std::string value = eq == std::string::npos ? "" : line.substr(eq + 1);
    for (size_t at = value.find("\\n"); at != std::string::npos; at = value.find("\\n", at + 1)) value.replace(at, 2, "\n");
    meta[line.substr(0, eq)] = value;
  }
  try {
    const cglab::RenderJob job = cglab::jobFromMetadata(meta);
    cglab::prepare(job.step, job.sets);  // what render does first with it
  } catch (const cglab::InputError&) {
  }
  if (meta.count("cglab.figure")) try {
      cglab::validateFigure(cglab::FigureSpec::fromJsonText(meta.at("cglab.figure"), "fuzz.png"));
    } catch (const cglab::InputError&) {
    }
  return 0;
}
