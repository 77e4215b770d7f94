// This process's environment, and the programs on its PATH (POSIX calls: a port changes common/os/ alone).
#pragma once

#include <string>

namespace cglab {

// The executable a command name runs: itself when it holds a '/', else the first in PATH; "" when none.
std::string findExecutable(const std::string& name);

// This process's own environment: NAME set to `value` (children started after see it), or taken out.
void setEnvironment(const std::string& name, const std::string& value);
void unsetEnvironment(const std::string& name);
// This process's id: a name no other process of the machine uses at the same time.
long processId();

}  // namespace cglab
