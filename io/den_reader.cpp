// VolPack .den density files (u8 only), read with full size checks.
#include <cstdio>
#include <string>

#include "io/den_format.h"
#include "io/file_util.h"
#include "io/format_readers.h"

namespace tcvol {

Volume readDen(const std::string& path) {
  using namespace io_detail;
  FilePtr f = openForReading(path);
  const std::string what = "cannot read VolPack .den '" + path + "': ";
  const std::uint64_t size = fileSize(path);
  if (size < kDenHeaderBytes)
    throw Error(what + "file has " + std::to_string(size) + " bytes, shorter than the " +
                std::to_string(kDenHeaderBytes) + "-byte header");
  unsigned char raw[kDenHeaderBytes];
  if (std::fread(raw, 1, kDenHeaderBytes, f.get()) != kDenHeaderBytes)
    throw Error(what + "could not read the header");
  DenHeader h;
  if (!decodeDenHeader(raw, h)) throw Error(what + "not a density file (bad version field)");

  Dims dims{h.mapLen[0], h.mapLen[1], h.mapLen[2]};
  const std::string d = dimsText(dims[0], dims[1], dims[2]);
  for (auto n : dims)
    if (n < 1) throw Error(what + "invalid dimensions " + d + " in the header");
  const std::int64_t count = dims[0] * dims[1] * dims[2];  // < 2^45: no overflow
  if (h.length != count)
    throw Error(what + "inconsistent header: voxel count " + std::to_string(h.length) +
                " but dimensions " + d + " (" + std::to_string(count) + " voxels)");
  const std::uint64_t expected = kDenHeaderBytes + static_cast<std::uint64_t>(count);
  if (size != expected)
    throw Error(what + "header says " + d + " (" + std::to_string(expected) +
                " bytes with the header) but the file has " + std::to_string(size) + " bytes");

  Volume vol(VoxelType::U8, dims);  // checks memory before allocating
  if (std::fread(vol.bytes(), 1, vol.byteCount(), f.get()) != vol.byteCount())
    throw Error(what + "short read of the voxel data");
  vol.updateStatistics();
  return vol;
}

}  // namespace tcvol
