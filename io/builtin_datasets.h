#pragma once
// Datasets generated in code, named builtin:NAME (see docs/datasets.md).
#include <string>
#include <vector>

#include "renderer/volume.h"

namespace tcvol {

std::vector<std::string> builtinNames();
bool isBuiltin(const std::string& spec);           // starts with "builtin:"
// Name without the prefix; throws Error. "phantom:N" is the CT-like phantom at N^3 voxels
// (N in 16..2048; "phantom" alone is 128^3), for tests and benchmarks of large volumes.
Volume makeBuiltin(const std::string& name);
// The phantom at n^3 u8 voxels (docs/datasets.md): generated in parallel, row by row.
Volume makePhantom(int n);

}  // namespace tcvol
