// libFuzzer target: CameraPath::parse on arbitrary text.
#include <sstream>

#include "io/camera_path.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  tcvol::fuzz::expectCleanOutcome([&] { (void)tcvol::CameraPath::parse(in, "fuzz"); });
  return 0;
}
