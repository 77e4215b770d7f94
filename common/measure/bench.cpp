#include "common/app/cli.h"
namespace cglab { int runBench(const std::vector<std::string>&) { return 1; } }
