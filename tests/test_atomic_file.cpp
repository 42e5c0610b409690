// renderer/atomic_file.h: all-or-nothing outputs, reasons in the messages, a full disk.
#include "renderer/atomic_file.h"

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "renderer/error.h"
#include "renderer/image.h"
#include "test_util.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

using test::freshDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Names in `dir` other than `keep` (temporaries left behind show here).
std::vector<std::string> others(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> v;
  for (auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), n) == keep.end()) v.push_back(n);
  }
  return v;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  const fs::path d = freshDir("atomic-basic");
  writeFileAtomically((d / "a.txt").string(), "hello\n");
  writeFileAtomically((d / "a.txt").string(), "again\n");
  EXPECT_EQ(slurp(d / "a.txt"), "again\n");
  EXPECT_TRUE(others(d, {"a.txt"}).empty());
}

TEST(AtomicFile, ModeFollowsTheUmask) {
  const fs::path d = freshDir("atomic-umask");
  const mode_t old = ::umask(027);
  writeFileAtomically((d / "m.txt").string(), "x");
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat((d / "m.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(AtomicFile, SymlinkAtTheTargetIsReplacedNotFollowed) {
  const fs::path d = freshDir("atomic-symlink");
  {
    std::ofstream(d / "victim") << "precious";
  }
  fs::create_symlink(d / "victim", d / "out.png");
  writeFileAtomically((d / "out.png").string(), "new");
  EXPECT_EQ(slurp(d / "victim"), "precious");
  EXPECT_FALSE(fs::is_symlink(d / "out.png"));
  EXPECT_EQ(slurp(d / "out.png"), "new");
}

TEST(AtomicFile, FailureKeepsTheOldFileAndRemovesTheTemporary) {
  const fs::path d = freshDir("atomic-keep");
  {
    std::ofstream(d / "old.txt") << "old";
  }
  {
    AtomicFile f((d / "old.txt").string());
    f.write("new, but never committed");
    EXPECT_TRUE(fs::exists(f.temporary()));
  }  // destroyed without commit(): an exception on the way, say
  EXPECT_EQ(slurp(d / "old.txt"), "old");
  EXPECT_TRUE(others(d, {"old.txt"}).empty());
}

TEST(AtomicFile, MessagesSayWhy) {
  const fs::path d = freshDir("atomic-why");
  fs::create_directories(d / "sub");
  EXPECT_NE(errorOf([&] { writeFileAtomically((d / "sub").string(), "x"); }).find("is a directory"), std::string::npos);
  EXPECT_NE(errorOf([&] { writeFileAtomically((d / "nope" / "x.png").string(), "x"); }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { writeFileAtomically((d / std::string(256, 'n')).string(), "x"); }).find("File name too long"),
            std::string::npos);
  {
    std::ofstream(d / "file") << "x";
  }
  EXPECT_NE(errorOf([&] { writeFileAtomically((d / "file" / "x.png").string(), "x"); }).find("not a folder"),
            std::string::npos);
  EXPECT_TRUE(others(d, {"sub", "file"}).empty());
}

TEST(AtomicFile, TheLongestLegalNameWorks) {
  const fs::path d = freshDir("atomic-long");
  const fs::path p = d / (std::string(251, 'l') + ".png");  // 255 characters
  writeFileAtomically(p.string(), "x");
  EXPECT_EQ(slurp(p), "x");
}

TEST(AtomicFile, OutputSetWritesAllOrNone) {
  const fs::path d = freshDir("atomic-set");
  {
    OutputSet set;
    set.add((d / "a.png").string(), "a");
    EXPECT_THROW(set.add((d / "missing" / "b.pfm").string(), "b"), Error);
  }  // the first one's temporary goes with the set
  EXPECT_TRUE(others(d, {}).empty());
  OutputSet set;
  set.add((d / "a.png").string(), "a");
  set.add((d / "b.pfm").string(), "b");
  EXPECT_FALSE(fs::exists(d / "a.png"));  // nothing shows before commit()
  set.commit();
  EXPECT_EQ(slurp(d / "a.png"), "a");
  EXPECT_EQ(slurp(d / "b.pfm"), "b");
  EXPECT_TRUE(others(d, {"a.png", "b.pfm"}).empty());
}

// Noise does not compress: a 1200x1200 image is a PNG of about 4 MB and a PFM of 17 MB.
Image noise(int w, int h) {
  Image img(w, h);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  for (auto& v : img.rgba) v = u(rng);
  return img;
}

// A 1 MB tmpfs, mounted for the test (root only).
struct SmallDisk {
  fs::path dir;
  bool mounted = false;
  explicit SmallDisk(const std::string& name) : dir(freshDir(name)) {
    mounted = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=1m") == 0;
  }
  ~SmallDisk() {
    if (mounted) ::umount(dir.c_str());
  }
};

TEST(AtomicFile, AFullDiskFailsClearlyAndKeepsTheOldFile) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a 1 MB tmpfs";
  SmallDisk disk("atomic-full");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  {
    std::ofstream(disk.dir / "shot.png") << "old png";
    std::ofstream(disk.dir / "shot.pfm") << "old pfm";
  }
  const Image img = noise(1200, 1200);
  ASSERT_GT(encodePng(img).size(), 4000000u);
  const std::string png = errorOf([&] { writePng(img, (disk.dir / "shot.png").string()); });
  const std::string pfm = errorOf([&] { writePfm(img, (disk.dir / "shot.pfm").string()); });
  EXPECT_NE(png.find("No space left on device"), std::string::npos) << png;
  EXPECT_NE(pfm.find("No space left on device"), std::string::npos) << pfm;
  EXPECT_EQ(slurp(disk.dir / "shot.png"), "old png");
  EXPECT_EQ(slurp(disk.dir / "shot.pfm"), "old pfm");
  EXPECT_TRUE(others(disk.dir, {"shot.png", "shot.pfm"}).empty());
}

}  // namespace
}  // namespace tcvol
