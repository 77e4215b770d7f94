// A step and its values as the address of the browser's page (docs/web.md): `#10.1?a=0.5&b=300&lang=zh`. The
// page opens what its address says and keeps the address in step with its panel; `cglab render --from F --link`
// and the deck's live links write such addresses for a figure's parameters.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace cglab {

class ParamSet;

struct Address {
  std::string step;                                          // "10.1"; "" for none
  std::vector<std::pair<std::string, std::string>> values;   // name, value text, in the address's order
  std::string lang;                                          // "zh", "en" or "" (the browser's language)
};

// The part after '#' (a leading '#' is skipped). Names and values are percent-decoded; an empty item is skipped.
Address parseAddress(const std::string& fragment);
// "#STEP?name=value&...": the values of `p` that differ from its defaults, in declaration order, then lang
// unless empty. Values are percent-encoded where they are not [A-Za-z0-9._~,/-]; "?" only where there is one.
std::string formatAddress(const std::string& step, const ParamSet& p, const std::string& lang = "");
// The same from a figure's values (name -> text, e.g. a PNG's cglab.param.* metadata), those equal to the
// defaults of `defaults` left out.
std::string formatAddress(const std::string& step, const ParamSet& defaults,
                          const std::vector<std::pair<std::string, std::string>>& values, const std::string& lang = "");

}  // namespace cglab
