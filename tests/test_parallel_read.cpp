// Reading a file block in parallel chunks (io/parallel_read.h): the same bytes as one serial
// read for any chunk size, thread count and offset; a file shorter than the block is an error
// that says how far it goes; a raw volume read this way equals the file.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/parallel_read.h"
#include "io/volume_io.h"
#include "renderer/error.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

std::vector<std::uint8_t> randomBytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(rng());
  return b;
}

std::string writeFile(const std::string& name, const std::vector<std::uint8_t>& bytes) {
  const std::string p = (test::outputDir() / name).string();
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return p;
}

struct Fd {
  int fd;
  explicit Fd(const std::string& p) : fd(::open(p.c_str(), O_RDONLY)) {}
  ~Fd() { if (fd >= 0) ::close(fd); }
};

}  // namespace

TEST(ParallelRead, ChunksEqualTheSerialRead) {
  const std::vector<std::uint8_t> file = randomBytes((std::size_t(3) << 20) + 12345, 7);
  const std::string p = writeFile("parallel-read.bin", file);
  Fd f(p);
  ASSERT_GE(f.fd, 0);
  for (std::size_t offset : {std::size_t(0), std::size_t(1), std::size_t(4099)})
    for (std::size_t chunk : {std::size_t(4096), std::size_t(65537), std::size_t(1) << 20, io_detail::kReadChunk})
      for (int threads : {1, 2, 3, 8}) {
        SCOPED_TRACE("offset " + std::to_string(offset) + ", chunk " + std::to_string(chunk) + ", " + std::to_string(threads) + " threads");
        const std::size_t n = file.size() - offset;
        std::vector<std::uint8_t> got(n, 0xAB);
        io_detail::readFileBlock(f.fd, offset, got.data(), n, "x: ", threads, chunk);
        ASSERT_TRUE(std::equal(got.begin(), got.end(), file.begin() + static_cast<std::ptrdiff_t>(offset)));
      }
}

TEST(ParallelRead, AFileShorterThanTheBlockIsAnError) {
  const std::vector<std::uint8_t> file = randomBytes(100000, 3);
  const std::string p = writeFile("parallel-read-short.bin", file);
  Fd f(p);
  ASSERT_GE(f.fd, 0);
  for (int threads : {1, 3}) {
    std::vector<std::uint8_t> got(150000);
    try {
      io_detail::readFileBlock(f.fd, 0, got.data(), got.size(), "cannot read 'x': ", threads, 4096);
      ADD_FAILURE() << "a short file was read without an error";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()),
                "cannot read 'x': the file ends after 100000 of the 150000 bytes of voxel data (was it truncated while being read?)");
    }
    // Past the end altogether: nothing there.
    try {
      io_detail::readFileBlock(f.fd, 200000, got.data(), 10, "y: ", threads, 4096);
      ADD_FAILURE() << "a block past the end was read without an error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("ends after 0 of the 10 bytes"), std::string::npos) << e.what();
    }
  }
  // A descriptor that cannot be read: the system's reason.
  std::vector<std::uint8_t> got(10);
  EXPECT_THROW(io_detail::readFileBlock(-1, 0, got.data(), got.size(), "z: "), Error);
}

TEST(ParallelRead, ARawVolumeOfSeveralChunksEqualsTheFile) {
  // 160 x 200 x 150 u16 (9.6 MB: a mapped buffer, several chunks on every thread count).
  const Dims dims{160, 200, 150};
  const std::vector<std::uint8_t> file = randomBytes(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]) * 2, 11);
  const std::string p = writeFile("parallel-read.raw", file);
  RawOptions o;
  o.dims = dims;
  o.type = VoxelType::U16;
  Volume v = loadVolume(p, o);
  ASSERT_EQ(v.byteCount(), file.size());
  const Volume& cv = v;
  EXPECT_TRUE(std::equal(file.begin(), file.end(), cv.bytes()));
  // A file one byte short of its --dims is refused up front with the sizes.
  const std::string q = writeFile("parallel-read-short.raw", std::vector<std::uint8_t>(file.begin(), file.end() - 1));
  try {
    loadVolume(q, o);
    ADD_FAILURE() << "a short raw file was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs 9600000 bytes but the file has 9599999 bytes"), std::string::npos) << e.what();
  }
}
