// libFuzzer target: the pfm reader on arbitrary bytes (a file named *.pfm).
#include "renderer/image.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcvol::fuzz::writeInput(data, size, ".pfm");
  tcvol::fuzz::expectCleanOutcome([&] { (void)tcvol::readPfm(path); });
  return 0;
}
