// Every file cglab writes is written atomically: made under a temporary name in the target's folder (same
// extension, so that a writer choosing its format by extension picks the right one), then renamed over the
// target; a write that fails removes the temporary, so no half-written file is ever left behind.
#pragma once

#include <functional>
#include <string>

namespace cglab {

// `write` makes the file at the temporary path it is given, which is then renamed over `path`, or removed
// when `write` throws. A folder that does not exist is an InputError naming it.
void writeAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// Text written atomically, the write checked (a full disk throws, and leaves neither the file nor a temporary).
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace cglab
