// Fuzzes `--set name=value` (common/params/params.h) against every parameter of every step: any text is
// taken (and then formats and parses back to the same value) or refused with an InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/lesson/step.h"
#include "common/params/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto& factory : cglab::steps()) {
    cglab::ParamSet p(factory()->params());
    try {
      p.set(text);  // as written: "name=value"
    } catch (const cglab::InputError&) {
    }
    for (const auto& d : p.decls()) {  // and as the value of each parameter
      try {
        p.set(d.name, text);
        if (!d.isText() && p.decl(d.name).parse(p.text(d.name)) != p.value(d.name)) std::abort();  // must round-trip
      } catch (const cglab::InputError&) {
      }
    }
  }
  return 0;
}
