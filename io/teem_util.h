#pragma once
// Shared by the NRRD reader and writer (internal to tcvol_io).
#include <string>

namespace tcvol::io_detail {

// Takes (and clears) teem's nrrd error stack as one line, outermost message first.
std::string takeNrrdError();

}  // namespace tcvol::io_detail
