// libFuzzer target: the raw reader. The first 4 bytes choose --dims (1..16 each) and --type,
// the endianness; the rest is the file.
#include "io/volume_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  tcvol::RawOptions opt;
  opt.dims = tcvol::Dims{1 + data[0] % 16, 1 + data[1] % 16, 1 + data[2] % 16};
  const tcvol::VoxelType types[] = {tcvol::VoxelType::U8, tcvol::VoxelType::U16, tcvol::VoxelType::I16, tcvol::VoxelType::F32};
  opt.type = types[data[3] % 4];
  opt.bigEndian = (data[3] & 4) != 0;
  const std::string path = tcvol::fuzz::writeInput(data + 4, size - 4, ".raw");
  tcvol::fuzz::expectCleanOutcome([&] { (void)tcvol::loadVolume(path, opt); });
  return 0;
}
