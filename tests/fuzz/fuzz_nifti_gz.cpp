// libFuzzer target: the NIfTI reader on arbitrary bytes as a .nii.gz (gzip streams, their
// trailers and the sizes they claim).
#include "io/volume_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcvol::fuzz::writeInput(data, size, ".nii.gz");
  tcvol::fuzz::expectCleanOutcome([&] { (void)tcvol::loadVolume(path, tcvol::RawOptions{}); });
  return 0;
}
