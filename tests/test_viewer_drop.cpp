// A file dropped on the window opens (GLFW's drop callback; the events file's `drop`), and a
// bad one leaves the old volume with its error shown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/volume_writers.h"
#include "tests/viewer_run.h"

namespace tcvol {
namespace {

#ifdef TCVOL_HAVE_UI

TEST(ViewerDrop, ADroppedFileOpensAndABadOneKeepsTheVolume) {
  namespace fs = std::filesystem;
  Volume v(VoxelType::U8, {12, 10, 8});
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.setRaw(i, static_cast<double>(i % 200));
  v.updateStatistics();
  const fs::path file = test::outputDir() / "dropped.nii.gz";
  writeNifti(v, file.string());
  const test::ViewRun r = test::runView("view-drop", "3 drop \"" + file.string() + "\"\n8 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.state["volume"], file.string());
  EXPECT_EQ(r.state["dims"], nlohmann::json::array({12, 10, 8}));
  EXPECT_EQ(r.state["error"], "");
  const fs::path bad = test::outputDir() / "dropped-bad.nrrd";
  std::ofstream(bad) << "not a volume\n";
  const test::ViewRun b = test::runView("view-drop-bad", "3 drop \"" + bad.string() + "\"\n8 move 0 0\n");
  ASSERT_EQ(b.rc, 0) << b.log;
  EXPECT_EQ(b.state["volume"], "builtin:efield");
  EXPECT_NE(b.state["error"].get<std::string>().find(bad.string()), std::string::npos) << b.state["error"];
}

#endif

}  // namespace
}  // namespace tcvol
