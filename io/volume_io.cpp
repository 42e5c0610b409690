#include "io/volume_io.h"

#include "io/builtin_datasets.h"

namespace tcvol {

// Placeholder dispatch: built-ins only until the readers land.
Volume loadVolume(const std::string& spec, const RawOptions&) {
  if (isBuiltin(spec)) return makeBuiltin(spec.substr(8));
  throw Error("cannot read '" + spec + "': file readers not built yet");
}

}  // namespace tcvol

namespace tcvol {
Dims parseDims(const std::string& t) { throw Error("--dims not supported yet: " + t); }
glm::dvec3 parseSpacing(const std::string& t) { throw Error("--spacing not supported yet: " + t); }
}  // namespace tcvol
