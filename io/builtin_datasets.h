#pragma once
// Datasets generated in code, named builtin:NAME (see docs/datasets.md).
#include <string>
#include <vector>

#include "renderer/volume.h"

namespace tcvol {

std::vector<std::string> builtinNames();
bool isBuiltin(const std::string& spec);           // starts with "builtin:"
Volume makeBuiltin(const std::string& name);       // name without the prefix; throws Error

}  // namespace tcvol
