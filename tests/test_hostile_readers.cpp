// Readers that are right or refuse (README.md, "Reliability"): sizes checked against the
// file before anything is allocated, gzip that is not gzip or is corrupt, NIfTI vox_offset,
// clear messages (the system's reason, teem's and niftilib's chatter kept off stderr).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <zlib.h>

#include "io/volume_io.h"
#include "renderer/error.h"
#include "test_util.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

fs::path dir() {
  const fs::path d = test::outputDir() / "hostile-readers";
  fs::create_directories(d);
  return d;
}

fs::path put(const std::string& name, const std::string& bytes) {
  const fs::path p = dir() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  return p;
}

std::string gz(const std::string& data) {
  uLongf n = compressBound(data.size()) + 64;
  std::string out(n, '\0');
  z_stream s{};
  deflateInit2(&s, 6, Z_DEFLATED, 16 + 15, 8, Z_DEFAULT_STRATEGY);  // gzip wrapper
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  s.avail_in = static_cast<uInt>(data.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = static_cast<uInt>(n);
  deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  return out;
}

std::string errorOf(const fs::path& p) {
  try {
    loadVolume(p.string());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// stderr of `tcvol info FILE` (and its exit status).
std::pair<int, std::string> info(const fs::path& p, const std::string& prefix = "") {
  const std::string cmd = prefix + " '" + std::string(TCVOL_BINARY) + "' info '" + p.string() + "' 2>&1 >/dev/null";
  std::string err;
  FILE* f = ::popen(cmd.c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) err.append(buf, n);
  const int st = ::pclose(f);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, err};
}

const std::string kHead = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n";

TEST(HostileReaders, NrrdThatClaimsMoreThanItHoldsIsRefusedFirst) {
  const fs::path p = put("claims.nrrd", "NRRD0004\ntype: double\ndimension: 3\nsizes: 600 600 600\nendian: little\nencoding: raw\n\nxx");
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("needs 1728000000 bytes of raw data, the file holds 2"), std::string::npos) << e;
}

TEST(HostileReaders, NrrdGzipThatIsNotGzipOrIsCorruptFails) {
  const std::string data(8, '\x05');
  EXPECT_EQ(errorOf(put("ok-gzip.nrrd", kHead + "encoding: gzip\n\n" + gz(data))), "");
  const std::string plain = errorOf(put("plain.nrrd", kHead + "encoding: gzip\n\n" + data));
  EXPECT_NE(plain.find("not gzip-compressed"), std::string::npos) << plain;
  std::string bad = gz(data);
  bad[bad.size() - 1] ^= 0x55;  // the length field of the trailer
  const std::string corrupt = errorOf(put("corrupt.nrrd", kHead + "encoding: gzip\n\n" + bad));
  EXPECT_NE(corrupt.find("corrupt gzip data"), std::string::npos) << corrupt;
  const std::string claims = errorOf(put("gzip-claims.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 600 600 600\nendian: little\n"
                                                             "encoding: gzip\n\n" + gz(data)));
  EXPECT_NE(claims.find("gzip data can hold"), std::string::npos) << claims;
}

TEST(HostileReaders, NrrdSizesOutOfRangeSayWhat) {
  for (const char* s : {"-1 2 2", "18446744073709551616 2 2", "2 0 2", "2 x 2"}) {
    const std::string e = errorOf(put("sizes.nrrd", std::string("NRRD0004\ntype: uchar\ndimension: 3\nsizes: ") + s +
                                                        "\nencoding: raw\n\n12345678"));
    EXPECT_NE(e.find("is not a whole number from 1 to 10^18"), std::string::npos) << s << ": " << e;
  }
}

// Found by the fuzzer (fuzz_nrrd): teem leaked an airArray on a malformed magic line.
TEST(HostileReaders, NrrdMalformedMagicIsRefusedBeforeTeem) {
  for (const std::string magic : {"NRRDnan\n\n", "NRRD0nan004\ntype: uchar\n", "NRRD00044\n", "NRRD0009\n"}) {
    const std::string e = errorOf(put("magic.nrrd", magic));
    EXPECT_NE(e.find("the first line must be the magic NRRD0001 .. NRRD0005"), std::string::npos) << e;
  }
}

// Found by the fuzzer (fuzz_nrrd): a second gzip member cut short made teem's reader leak
// its inflate state; it is a corrupt stream before teem reads it.
TEST(HostileReaders, NrrdGzipWithATruncatedSecondMemberIsCorrupt) {
  const unsigned char bytes[] = {0x1f, 0x8b, 0x08, 0x00, 0xd2, 0xac, 0x20, 0x6b, 0x02, 0xff, 0x63, 0x50, 0xf5, 0xca, 0x9f,
                                 0xb2, 0xf3, 0x1e, 0x87, 0x6e, 0x1f, 0x8b, 0x08, 0x00, 0xd2, 0xac, 0x20};
  const std::string e = errorOf(put("member.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 2 2\nencoding: gzip\n"
                                                   "spacings: 1 1 2\n\n" + std::string(reinterpret_cast<const char*>(bytes), sizeof bytes)));
  EXPECT_NE(e.find("corrupt gzip data (zlib: unexpected end of file)"), std::string::npos) << e;
}

// Found by the fuzzer (fuzz_nrrd): a header ended by a line of NUL bytes instead of a blank
// line made teem's gzip reader leak.
TEST(HostileReaders, NrrdHeaderWithoutItsBlankLineIsRefused) {
  const std::string head = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 2 2\nencoding: gzip\nspacings: 1 1 2\n";
  const std::string nul = errorOf(put("nul.nrrd", head + std::string(30, '\0') + "\x08" + std::string(1, '\0') + "Nnank"));
  EXPECT_NE(nul.find("a NUL byte in header line 7"), std::string::npos) << nul;
  const std::string open = errorOf(put("open.nrrd", head));
  EXPECT_NE(open.find("no blank line ends the header"), std::string::npos) << open;
}

TEST(HostileReaders, NrrdHeaderLinesHaveALimit) {
  const std::string e = errorOf(put("long.nrrd", kHead + "content: " + std::string(10000, 'a') + "\n\n12345678"));
  EXPECT_NE(e.find("longer than 4096 bytes"), std::string::npos) << e;
}

TEST(HostileReaders, NrrdSuccessPrintsNothing) {
  // One byte more than the data: teem's "file not at EOF" warning stays off the terminal.
  const auto [rc, err] = info(put("extra.nrrd", kHead + "encoding: raw\n\n123456789"));
  EXPECT_EQ(rc, 0) << err;
  EXPECT_EQ(err, "");
}

std::string niftiHeader(int nx, int ny, int nz, short datatype, short bitpix, float voxOffset) {
  std::string h(352, '\0');
  auto put32 = [&](std::size_t at, std::int32_t v) { std::memcpy(&h[at], &v, 4); };
  auto put16 = [&](std::size_t at, std::int16_t v) { std::memcpy(&h[at], &v, 2); };
  put32(0, 348);
  const std::int16_t dim[8] = {3, static_cast<std::int16_t>(nx), static_cast<std::int16_t>(ny), static_cast<std::int16_t>(nz), 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put16(40 + 2 * i, dim[i]);
  put16(70, datatype);
  put16(72, bitpix);
  const float pixdim[8] = {1, 1, 1, 1, 0, 0, 0, 0};
  std::memcpy(&h[76], pixdim, sizeof pixdim);
  std::memcpy(&h[108], &voxOffset, 4);
  std::memcpy(&h[344], "n+1", 4);
  return h;
}

TEST(HostileReaders, NiftiVoxOffsetBelow352IsRefused) {
  const std::string data(8, '\x09');
  EXPECT_EQ(errorOf(put("ok.nii", niftiHeader(2, 2, 2, 2, 8, 352) + data)), "");
  for (float off : {0.f, -4.f, 348.f, 351.f, 352.5f}) {
    const std::string e = errorOf(put("offset.nii", niftiHeader(2, 2, 2, 2, 8, off) + data));
    EXPECT_NE(e.find("vox_offset"), std::string::npos) << off << ": " << e;
  }
}

TEST(HostileReaders, NiftiGzipThatClaimsGigabytesIsRefusedBeforeAllocating) {
  const fs::path p = put("claims.nii.gz", gz(niftiHeader(600, 600, 600, 16, 32, 352)));
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("gzip file can hold"), std::string::npos) << e;
}

TEST(HostileReaders, NiftiChatterStaysOffTheTerminal) {
  const auto [rc, err] = info(put("garbage.nii", std::string(400, '\x17')));
  EXPECT_EQ(rc, 1);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(HostileReaders, AnUnreadableFileSaysPermissionDenied) {
  const fs::path p = put("secret.nii", niftiHeader(2, 2, 2, 2, 8, 352) + std::string(8, '\x01'));
  ::chmod(p.c_str(), 0);
  ::chmod(dir().c_str(), 0755);
  const std::string asNobody = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups" : "";
  const auto [rc, err] = info(p, asNobody);
  ::chmod(p.c_str(), 0644);
  if (::geteuid() == 0 && err.find("setpriv") != std::string::npos) GTEST_SKIP() << "setpriv failed: " << err;
  EXPECT_EQ(rc, 1) << err;
  EXPECT_NE(err.find("Permission denied"), std::string::npos) << err;
}

}  // namespace
}  // namespace tcvol
