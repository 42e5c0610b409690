// Headerless raw voxels described by --dims, --type, --endian (and --spacing).
#include <cstdio>
#include <string>

#include "io/file_util.h"
#include "io/format_readers.h"
#include "io/parallel_read.h"

namespace tcvol {

Volume readRaw(const std::string& path, const RawOptions& opts) {
  using namespace io_detail;
  FilePtr f = openForReading(path);
  const std::string what = "cannot read raw file '" + path + "': ";
  if (!opts.dims || !opts.type) throw Error(what + "raw data needs --dims NXxNYxNZ and --type");
  const Dims dims = *opts.dims;
  const VoxelType type = *opts.type;
  std::size_t expected;
  try {
    expected = checkedVolumeBytes(dims, voxelTypeSize(type));
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  const std::uint64_t size = fileSize(path);
  if (size != expected)
    throw Error(what + "--dims " + dimsText(dims[0], dims[1], dims[2]) + " --type " +
                voxelTypeName(type) + " needs " + std::to_string(expected) +
                " bytes but the file has " + std::to_string(size) + " bytes");

  Volume vol(type, dims, opts.spacing.value_or(glm::dvec3(1, 1, 1)));
  // Straight into the volume's (untouched) storage, in parallel chunks (io/parallel_read.h).
  readFileBlock(::fileno(f.get()), 0, vol.bytes(), vol.byteCount(), what);
  if (opts.bigEndian != hostIsBigEndian())
    swapBytes(vol.bytes(), vol.voxelCount(), voxelTypeSize(type));
  vol.updateStatistics();
  return vol;
}

}  // namespace tcvol
