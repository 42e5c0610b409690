// libFuzzer target: the nrrd reader on arbitrary bytes (a file named *.nrrd).
#include "io/volume_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcvol::fuzz::writeInput(data, size, ".nrrd");
  tcvol::fuzz::expectCleanOutcome([&] { (void)tcvol::loadVolume(path, tcvol::RawOptions{}); });
  return 0;
}
