// The viewer's defaults (docs/viewer.md, "Defaults"): shading on, the value window from the
// data's range; `tcvol render` keeps the type range and shading off.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "tests/viewer_run.h"

namespace tcvol {
namespace {

#ifdef TCVOL_HAVE_UI

namespace fs = std::filesystem;

// A u8 raw volume whose values span 0..130 of the type's 0..255 (like ch2better).
fs::path rampVolume() {
  const fs::path p = test::outputDir() / "ramp-0-130.raw";
  std::vector<std::uint8_t> v(16 * 16 * 16);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>((i * 131) / v.size());
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size()));
  return p;
}

TEST(ViewerDefaults, ShadedAndWindowedToTheData) {
  const fs::path raw = rampVolume();
  const std::string volume = "'" + raw.string() + "' --dims 16x16x16 --type u8 ";
  const test::ViewRun r = test::runView("view-defaults", "", volume + "--frames 3");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_TRUE(r.state["settings"]["shading"].get<bool>());
  EXPECT_EQ(r.state["value_window"], nlohmann::json::array({0.0, 130.0}));
  // Asked for: off, and the window given.
  const test::ViewRun off = test::runView("view-defaults-off", "", volume + "--frames 3 --no-shading --window 0,255");
  ASSERT_EQ(off.rc, 0) << off.log;
  EXPECT_FALSE(off.state["settings"]["shading"].get<bool>());
  EXPECT_EQ(off.state["value_window"], nlohmann::json::array({0.0, 255.0}));
  // The CLI's render and info keep the type range (the bench's figures are at those defaults).
  const fs::path log = test::outputDir() / "view-defaults-info.log";
  const std::string cmd = std::string("'") + TCVOL_BINARY + "' info " + volume + "> '" + log.string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_NE(test::readText(log).find("window:      0 .. 255"), std::string::npos) << test::readText(log);
}

#endif

}  // namespace
}  // namespace tcvol
