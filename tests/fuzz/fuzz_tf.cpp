// libFuzzer target: TransferFunction::parse on arbitrary text.
#include <sstream>

#include "renderer/transfer_function.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  tcvol::fuzz::expectCleanOutcome([&] { (void)tcvol::TransferFunction::parse(in, "fuzz"); });
  return 0;
}
