// The viewer's recent files (view/recent_files.h): newest first, no repeats, at most
// kMaxRecent, kept in a file across sessions; a broken file is a warning, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/test_util.h"
#include "tests/viewer_run.h"
#include "view/recent_files.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

using test::freshDir;

TEST(RecentFiles, NewestFirstWithoutRepeatsCappedAndAbsolute) {
  RecentFiles r;
  r.add("/data/a.nii");
  r.add("/data/b.nrrd");
  r.add("/data/a.nii");  // again: to the front, once
  ASSERT_EQ(r.entries().size(), 2u);
  EXPECT_EQ(r.entries()[0], "/data/a.nii");
  EXPECT_EQ(r.entries()[1], "/data/b.nrrd");
  r.add("builtin:efield");  // built-ins have their own buttons
  r.add("bad\nname");       // cannot be a line of the file
  EXPECT_EQ(r.entries().size(), 2u);
  r.add("rel/c.nii");  // relative: made absolute
  EXPECT_EQ(r.entries()[0], (fs::current_path() / "rel/c.nii").lexically_normal().string());
  for (int i = 0; i < 20; ++i) r.add("/data/f" + std::to_string(i) + ".nii");
  ASSERT_EQ(r.entries().size(), kMaxRecent);
  EXPECT_EQ(r.entries()[0], "/data/f19.nii");
  EXPECT_EQ(r.entries().back(), "/data/f10.nii");
}

TEST(RecentFiles, KeptAcrossSessionsInTheStateFolder) {
  const fs::path dir = freshDir("recent-persist");
  const std::string file = (dir / "state" / "tcvol" / "recent-files").string();
  {
    RecentFiles r(file);
    EXPECT_EQ(r.load(), "");  // no file yet: an empty list, no warning
    r.add("/data/a.nii");
    r.add("/data/b.nrrd");
    EXPECT_EQ(r.save(), "");
  }
  RecentFiles again(file);
  EXPECT_EQ(again.load(), "");
  ASSERT_EQ(again.entries().size(), 2u);
  EXPECT_EQ(again.entries()[0], "/data/b.nrrd");
  // The default place follows XDG_STATE_HOME, else HOME.
  const char* was = std::getenv("XDG_STATE_HOME");
  const std::string saved = was ? was : "";
  ::setenv("XDG_STATE_HOME", dir.c_str(), 1);
  EXPECT_EQ(RecentFiles::defaultFile(), (dir / "tcvol" / "recent-files").string());
  ::unsetenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  if (home) {
    EXPECT_EQ(RecentFiles::defaultFile(), std::string(home) + "/.local/state/tcvol/recent-files");
  }
  if (was) ::setenv("XDG_STATE_HOME", saved.c_str(), 1);
}

TEST(RecentFiles, ABrokenFileIsIgnoredWithAWarning) {
  const fs::path dir = freshDir("recent-broken");
  auto check = [&](const std::string& name, const std::string& bytes) {
    const fs::path f = dir / name;
    std::ofstream(f, std::ios::binary) << bytes;
    RecentFiles r(f.string());
    r.add("/kept/before.nii");
    const std::string w = r.load();
    EXPECT_NE(w.find("ignored"), std::string::npos) << name << ": " << w;
    EXPECT_EQ(w.find('\n'), std::string::npos) << name;
    EXPECT_TRUE(r.entries().empty()) << name;
    // Saving afterwards replaces the broken file with a good one.
    r.add("/data/new.nii");
    EXPECT_EQ(r.save(), "");
    RecentFiles again(f.string());
    EXPECT_EQ(again.load(), "") << name;
    EXPECT_EQ(again.entries().size(), 1u) << name;
  };
  check("no-header", "/data/a.nii\n");
  check("nul", std::string("# tcvol recent files (newest first)\n/data/a\0b.nii\n", 47));
  check("long-line", "# tcvol recent files (newest first)\n" + std::string(5000, 'x') + "\n");
  check("binary", std::string("\x89PNG\r\n\x1a\n", 8));
  fs::create_directories(dir / "a-folder");
  RecentFiles folder((dir / "a-folder").string());
  EXPECT_NE(folder.load().find("not a regular file"), std::string::npos);
}

#ifdef TCVOL_HAVE_UI

// A file opened in the viewer is on the data panel's recent list of the next session, and a
// click on it opens it again.
TEST(RecentFiles, TheViewerKeepsOpenedFilesAndOpensOneFromTheList) {
  const fs::path dir = freshDir("recent-viewer");
  const fs::path vol = dir / "sphere.nrrd";
  const test::CliRun c = test::runTcvol("convert builtin:spheres '" + vol.string() + "'");
  ASSERT_EQ(c.rc, 0) << c.out;
  const std::string env = "XDG_STATE_HOME='" + (dir / "state").string() + "' ";
  // Session 1: open the file by typing its name.
  test::ViewRun r = test::runView("recent-1",
                                  "2 click @tab.data 0.5 0.5\n5 click @data.path 0.5 0.5\n8 type \"" + vol.string() +
                                      "\"\n9 key enter\n11 wait levels\n12 move 0 0\n",
                                  "", test::kViewSize, env);
  ASSERT_EQ(r.rc, 0) << r.log;
  ASSERT_EQ(r.state["volume"], vol.string());
  RecentFiles saved((dir / "state" / "tcvol" / "recent-files").string());
  EXPECT_EQ(saved.load(), "");
  ASSERT_EQ(saved.entries().size(), 1u);
  EXPECT_EQ(saved.entries()[0], vol.string());
  // Session 2 starts on a built-in; the list offers the file; a click opens it.
  r = test::runView("recent-2", "2 click @tab.data 0.5 0.5\n5 click @data.recent.0 0.5 0.5\n8 wait levels\n9 move 0 0\n", "",
                    test::kViewSize, env);
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.state["volume"], vol.string());
  EXPECT_EQ(r.state["error"], "");
}

#endif

}  // namespace
}  // namespace tcvol
