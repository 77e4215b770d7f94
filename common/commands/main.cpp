#include "common/commands/cli.h"

int main(int argc, char** argv) { return cglab::runCli(std::vector<std::string>(argv + 1, argv + argc)); }
