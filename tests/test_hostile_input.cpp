// Hostile input and outputs through the tcvol binary (README.md, "Reliability"): every case
// ends with a one-line message and exit 1 (or 2 for a bad flag), never a signal, a hang or a
// file left half written.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_util.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

using test::CliRun;

// Runs `tcvol ARGS` through the shell (ARGS may hold redirections and quotes).
CliRun tcvol(const std::string& args, const std::string& prefix = "") { return test::runTcvol(args, prefix); }

fs::path freshDir(const std::string& name) {
  const fs::path d = test::outputDir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// "ulimit -v KB;" before a command, or nothing in a sanitizer build (ASan reserves far more
// address space than such a limit allows, so the binary could not even start).
#if defined(TCVOL_SANITIZED)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
std::string addressLimit(long kb) { return kSanitized ? "" : "ulimit -v " + std::to_string(kb) + ";"; }

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& d) { return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), {})); }

// One line on stderr: "tcvol: error: ..." holding `what`.
::testing::AssertionResult failsWith(const CliRun& r, const std::string& what, int rc = 1) {
  if (r.rc != rc) return ::testing::AssertionFailure() << "exit " << r.rc << " (expected " << rc << "): " << r.out;
  if (r.out.find(what) == std::string::npos) return ::testing::AssertionFailure() << "no '" << what << "' in: " << r.out;
  if (r.out.find("error") == std::string::npos) return ::testing::AssertionFailure() << "no error line: " << r.out;
  for (char c : r.out)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n')
      return ::testing::AssertionFailure() << "a raw control byte in the message: " << r.out;
  return ::testing::AssertionSuccess() << r.out;
}

const std::string kRender = "render -v builtin:spheres --size 64x48 ";

// --- outputs: all or nothing ------------------------------------------------------------

TEST(HostileOutputs, RenderWritesAllOutputsOrNone) {
  const fs::path d = freshDir("hostile-all-or-none");
  EXPECT_TRUE(failsWith(tcvol(kRender + "--out " + q(d / "ok.png") + " --pfm " + q(d / "missing" / "x.pfm")),
                        "does not exist"));
  EXPECT_EQ(entries(d), 0u) << "ok.png or a temporary was left";
  fs::create_directories(d / "stats-dir");
  EXPECT_TRUE(failsWith(tcvol(kRender + "--out " + q(d / "ok.png") + " --stats " + q(d / "stats-dir")), "is a directory"));
  EXPECT_EQ(entries(d), 1u);
  EXPECT_EQ(entries(d / "stats-dir"), 0u);
  const CliRun ok = tcvol(kRender + "--out " + q(d / "ok.png") + " --pfm " + q(d / "ok.pfm") + " --stats " + q(d / "ok.json"));
  ASSERT_EQ(ok.rc, 0) << ok.out;
  EXPECT_EQ(entries(d), 4u);
}

TEST(HostileOutputs, NonUtf8NamesGoIntoTheStats) {
  const fs::path d = freshDir("hostile-utf8");
  write(d / "v\xff.tf", "0 0 0 0 0\n1 1 1 1 1\n");
  const CliRun r = tcvol(kRender + "--tf " + q(d / "v\xff.tf") + " --out " + q(d / "a.png") + " --stats " + q(d / "s\xfe.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(slurp(d / "s\xfe.json").find("\xef\xbf\xbd"), std::string::npos);  // U+FFFD
}

TEST(HostileOutputs, ASymlinkAtTheOutputIsReplacedNotFollowed) {
  const fs::path d = freshDir("hostile-symlink");
  write(d / "victim", "precious");
  fs::create_symlink(d / "victim", d / "out.png");
  ASSERT_EQ(tcvol(kRender + "--out " + q(d / "out.png")).rc, 0);
  EXPECT_EQ(slurp(d / "victim"), "precious");
  EXPECT_FALSE(fs::is_symlink(d / "out.png"));
}

TEST(HostileOutputs, AFullDiskExitsOneAndKeepsTheOldFiles) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a 1 MB tmpfs";
  const fs::path d = freshDir("hostile-full");
  if (std::system(("mount -t tmpfs -o size=1m tmpfs " + q(d)).c_str()) != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  write(d / "a.png", "old png");
  write(d / "a.pfm", "old pfm");
  // 1024x1024 floats: a 12 MB PFM.
  const CliRun r = tcvol("render -v builtin:spheres --size 1024x1024 --out " + q(d / "a.png") + " --pfm " + q(d / "a.pfm"));
  EXPECT_TRUE(failsWith(r, "No space left on device"));
  EXPECT_EQ(slurp(d / "a.png"), "old png");
  EXPECT_EQ(slurp(d / "a.pfm"), "old pfm");
  EXPECT_EQ(entries(d), 2u);
  std::system(("umount " + q(d)).c_str());
}

TEST(HostileOutputs, ALegal255CharacterNameWorks) {
  const fs::path d = freshDir("hostile-long-name");
  const fs::path p = d / (std::string(251, 'x') + ".png");
  ASSERT_EQ(tcvol(kRender + "--out " + q(p)).rc, 0);
  EXPECT_TRUE(fs::exists(p));
  EXPECT_TRUE(failsWith(tcvol(kRender + "--out " + q(d / (std::string(256, 'y')))), "File name too long"));
}

// --- numbers from the command line --------------------------------------------------------

TEST(HostileNumbers, FlagsAreFiniteAndBounded) {
  EXPECT_TRUE(failsWith(tcvol(kRender + "--zoom nan"), "--zoom must lie in"));
  EXPECT_TRUE(failsWith(tcvol(kRender + "--zoom 1e9"), "--zoom must lie in"));
  const CliRun tiny = tcvol(kRender + "--zoom 1e-308");
  EXPECT_TRUE(failsWith(tiny, "got 1e-308"));
  EXPECT_LT(tiny.out.size(), 200u) << "a short message";
  EXPECT_TRUE(failsWith(tcvol(kRender + "--ert nan"), "--ert"));
  EXPECT_TRUE(failsWith(tcvol(kRender + "--budget inf"), "--budget"));
  EXPECT_TRUE(failsWith(tcvol(kRender + "--orbit nan --frames 2"), "--orbit"));
  EXPECT_NE(tcvol(kRender + "--threads 1024").rc, 0);
}

TEST(HostileNumbers, APlanLargerThanMemoryIsOutOfMemory) {
  EXPECT_TRUE(failsWith(tcvol(kRender.substr(0, kRender.find("--size")) + "--size 4096x4096 --threads 200",
                              "TCVOL_MAX_MEMORY=2G"),
                        "out of memory"));
  if (!kSanitized)
    EXPECT_TRUE(failsWith(tcvol(kRender.substr(0, kRender.find("--size")) + "--size 16384x16384", addressLimit(2000000)),
                          "out of memory"));
}

// Under an address-space limit 256 thread stacks do not fit: libgomp printed its own
// "Thread creation failed" and exited; now tcvol says how many could start, in one line.
TEST(HostileNumbers, ThreadsTheSystemCannotStartAreOneLine) {
  if (kSanitized) GTEST_SKIP() << "ulimit -v is not usable under ASan";
  const CliRun r = tcvol(kRender + "--threads 256 --pfm " + q(test::outputDir() / "threads-256.pfm"), addressLimit(1000000));
  EXPECT_TRUE(failsWith(r, "cannot start 256 threads"));
  EXPECT_EQ(r.out.find("libgomp"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_FALSE(fs::exists(test::outputDir() / "threads-256.pfm"));
  // A count that fits still renders under the same limit.
  EXPECT_EQ(tcvol(kRender + "--threads 8 --pfm " + q(test::outputDir() / "threads-8.pfm"), addressLimit(1000000)).rc, 0);
}

// A cell's footprint grows with the zoom; past the image's size every pixel is cast instead
// (--zoom 500 on a 6x5x4 volume took 2.1 GB and a minute), with the same image.
TEST(HostileNumbers, AHugeZoomCostsNoMoreThanTheImage) {
  const fs::path d = freshDir("hostile-zoom");
  std::string voxels(120, '\0');
  for (int i = 0; i < 120; ++i) voxels[i] = static_cast<char>((i * 7) % 256);
  write(d / "tiny.raw", voxels);
  const std::string base = "render -v " + q(d / "tiny.raw") + " --dims 6x5x4 --type u8 --size 400x300 --zoom 1000 ";
  ASSERT_EQ(tcvol(base + "--pfm " + q(d / "fast.pfm"), addressLimit(1000000)).rc, 0);
  ASSERT_EQ(tcvol(base + "--mode brute --pfm " + q(d / "brute.pfm")).rc, 0);
  EXPECT_TRUE(test::identical(readPfm((d / "fast.pfm").string()), readPfm((d / "brute.pfm").string())));
}

// --- files that never end or are not files ----------------------------------------------

TEST(HostileFiles, FifosDevicesAndFoldersAreRefusedUpFront) {
  const fs::path d = freshDir("hostile-fifo");
  ASSERT_EQ(::mkfifo((d / "f.nrrd").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((d / "f.tf").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((d / "f.pfm").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((d / "f.events").c_str(), 0600), 0);
  EXPECT_TRUE(failsWith(tcvol("render -v " + q(d / "f.nrrd")), "FIFO"));
  EXPECT_TRUE(failsWith(tcvol(kRender + "--tf " + q(d / "f.tf")), "FIFO"));
  EXPECT_TRUE(failsWith(tcvol("compare " + q(d / "f.pfm") + " " + q(d / "f.pfm")), "FIFO"));
  EXPECT_TRUE(failsWith(tcvol(kRender + "--tf /dev/zero"), "device"));
  EXPECT_TRUE(failsWith(tcvol("compare /dev/zero /dev/zero"), "device"));
  EXPECT_TRUE(failsWith(tcvol("render -v /dev/zero"), "device"));
  EXPECT_TRUE(failsWith(tcvol(kRender + "--tf " + q(d)), "directory"));
#ifdef TCVOL_HAVE_UI
  EXPECT_TRUE(failsWith(tcvol("view --headless -v builtin:spheres --size 96x64 --events " + q(d / "f.events")), "FIFO"));
  EXPECT_TRUE(failsWith(tcvol("view --headless -v builtin:spheres --size 96x64 --events /dev/zero"), "device"));
#endif
}

TEST(HostileFiles, LongLinesAreRefused) {
  const fs::path d = freshDir("hostile-long-line");
  write(d / "long.tf", std::string(100000, '0') + "\n");
  EXPECT_TRUE(failsWith(tcvol(kRender + "--tf " + q(d / "long.tf")), "line longer than"));
}

TEST(HostileFiles, ControlBytesAreNotEchoed) {
  const fs::path d = freshDir("hostile-control");
  write(d / "bad.events", "0 \x1b[31mboom\x07\n");
  const CliRun r = tcvol("view --headless -v builtin:spheres --size 96x64 --events " + q(d / "bad.events"));
#ifdef TCVOL_HAVE_UI
  EXPECT_TRUE(failsWith(r, "\\x1b[31mboom\\x07"));
#endif
}

// --- image comparison -------------------------------------------------------------------

TEST(HostileCompare, NanOrInfPixelsFailLoudly) {
  const fs::path d = freshDir("hostile-compare");
  Image ok(4, 3), bad(4, 3), inf(4, 3);
  for (auto& v : bad.rgba) v = std::numeric_limits<float>::quiet_NaN();
  inf.rgba[5] = std::numeric_limits<float>::infinity();
  writePfm(ok, (d / "ok.pfm").string());
  writePfm(bad, (d / "nan.pfm").string());
  writePfm(inf, (d / "inf.pfm").string());
  ASSERT_EQ(tcvol("compare " + q(d / "ok.pfm") + " " + q(d / "ok.pfm")).rc, 0);
  EXPECT_TRUE(failsWith(tcvol("compare " + q(d / "nan.pfm") + " " + q(d / "ok.pfm")), "NaN or Inf"));
  EXPECT_TRUE(failsWith(tcvol("compare " + q(d / "ok.pfm") + " " + q(d / "inf.pfm")), "NaN or Inf"));
  // Each comparison helper the tests use fails on such an image.
  for (const Image* img : {&bad, &inf}) {
    const ImageError e = compareImages(*img, ok);
    EXPECT_GT(e.nonFinite, 0u);
    EXPECT_FALSE(e.psnr >= 0);
    EXPECT_FALSE(e.rmse <= 1);
    EXPECT_FALSE(test::psnrAtLeast(*img, ok, 0, "hostile-compare-nan"));
    EXPECT_FALSE(test::identical(*img, ok));
  }
}

TEST(HostileCompare, APfmThatPromisesMoreThanItHoldsIsRefusedBeforeAllocating) {
  const fs::path d = freshDir("hostile-pfm");
  write(d / "big.pfm", "PF\n16384 8192\n-1.0\n");
  EXPECT_TRUE(failsWith(tcvol("compare " + q(d / "big.pfm") + " " + q(d / "big.pfm"), addressLimit(1000000)), "truncated"));
}

}  // namespace
}  // namespace tcvol
