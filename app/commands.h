#pragma once
// The tcvol subcommands: each takes its parsed arguments and returns an exit status.
// Errors are thrown as tcvol::Error and turned into one-line messages by main().
#include <string>
#include <vector>

namespace tcvol {

int runMain(int argc, char** argv);

}  // namespace tcvol
