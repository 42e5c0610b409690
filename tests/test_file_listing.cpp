// One folder for the viewer's file browser (view/file_listing.h): folders first, then the
// files a reader claims by their ending, in name order; hidden names and other files only
// when asked for; an unreadable folder is an error message, not an exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/test_util.h"
#include "tests/viewer_run.h"
#include "view/file_listing.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names(const FolderListing& l) {
  std::vector<std::string> v;
  for (auto& e : l.entries) v.push_back(e.folder ? e.name + "/" : e.name);
  return v;
}

TEST(FileListing, FoldersFirstThenVolumeFilesInNameOrder) {
  const fs::path d = test::outputDir() / "file-listing";
  fs::remove_all(d);
  fs::create_directories(d / "zeta");
  fs::create_directories(d / "Alpha");
  fs::create_directories(d / ".cache");
  for (const char* f : {"b.nrrd", "A.nii.gz", "c.NII", "notes.txt", ".hidden.nrrd", "scan.dcm"}) std::ofstream(d / f) << "x";
  fs::create_symlink(d / "missing", d / "dangling.nrrd");
  const FolderListing l = listFolder(d.string());
  EXPECT_EQ(l.error, "");
  EXPECT_EQ(l.folder, d.lexically_normal().string());
  EXPECT_EQ(names(l), (std::vector<std::string>{"Alpha/", "zeta/", "A.nii.gz", "b.nrrd", "c.NII", "scan.dcm"}));
  EXPECT_EQ(names(listFolder(d.string(), true, true)),
            (std::vector<std::string>{".cache/", "Alpha/", "zeta/", ".hidden.nrrd", "A.nii.gz", "b.nrrd", "c.NII", "notes.txt",
                                      "scan.dcm"}));
  EXPECT_TRUE(isVolumeFileName("x.nhdr"));
  EXPECT_FALSE(isVolumeFileName("x.png"));
  EXPECT_EQ(parentFolder((d / "zeta").string()), d.string());
  EXPECT_EQ(parentFolder((d / "zeta/").string()), d.string());
  EXPECT_EQ(parentFolder("/"), "/");
  const FolderListing none = listFolder((d / "no-such").string());
  EXPECT_NE(none.error.find("cannot read"), std::string::npos);
  EXPECT_TRUE(none.entries.empty());
}

#ifdef TCVOL_HAVE_UI

// The data panel's browser, driven like a user: "browse..." opens it at the folder typed, a
// double-click enters a folder, Enter opens the file selected.
TEST(FileListing, TheViewersBrowserOpensAFile) {
  const fs::path d = test::outputDir() / "file-browser";
  fs::remove_all(d);
  fs::create_directories(d / "sub");
  std::ofstream(d / "sub" / "notes.txt") << "not a volume";
  const fs::path vol = d / "sub" / "sphere.nrrd";
  const test::CliRun c = test::runTcvol("convert builtin:spheres '" + vol.string() + "'");
  ASSERT_EQ(c.rc, 0) << c.out;
  const test::ViewRun r = test::runView("file-browser", "2 click @tab.data 0.5 0.5\n5 click @data.path 0.5 0.5\n8 type \"" +
                                                            d.string() + "\"\n10 click @data.browse 0.5 0.5\n"
                                                            "14 dclick @browser.entry.0 0.3 0.5\n21 key enter\n24 wait levels\n25 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.state["volume"], vol.string());
  EXPECT_EQ(r.state["error"], "");
  // The browser is closed: its widgets are gone from the last frame.
  EXPECT_FALSE(r.state["widgets"].contains("browser.list"));
}

#endif

}  // namespace
}  // namespace tcvol
