// libFuzzer target: the viewer's state file reader (view/session_state.h) on arbitrary text.
#include <string>

#include "tests/fuzz/fuzz_util.h"
#include "view/session_state.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tcvol::fuzz::expectCleanOutcome([&] {
    const tcvol::SessionState s = tcvol::parseSessionState(text, "fuzz");
    // What was accepted writes and reads back equal.
    nlohmann::json j;
    j["session"] = tcvol::sessionJson(s);
    if (!(tcvol::parseSessionState(j.dump(), "fuzz") == s)) __builtin_trap();
  });
  return 0;
}
