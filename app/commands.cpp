#include "app/commands.h"

namespace tcvol {
int runMain(int, char**) { return 0; }
}  // namespace tcvol
