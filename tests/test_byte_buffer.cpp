// The voxel storage (renderer/byte_buffer.h): zeros without a pass, small buffers on the heap,
// large ones mapped on a 2 MiB boundary; a copy holds the same bytes and is independent; a
// volume's copies still share their bytes until one is written.
#include <cstdint>
#include <numeric>

#include <gtest/gtest.h>

#include "renderer/byte_buffer.h"
#include "renderer/volume.h"

using namespace tcvol;

TEST(ByteBuffer, ReadsAsZerosSmallOnTheHeapLargeMappedAndAligned) {
  for (std::size_t n : {std::size_t(1), std::size_t(4095), ByteBuffer::kMapThreshold - 1, ByteBuffer::kMapThreshold,
                        (std::size_t(9) << 20) + 3}) {
    SCOPED_TRACE(n);
    ByteBuffer b(n);
    ASSERT_EQ(b.size(), n);
    EXPECT_EQ(b.mapped(), n >= ByteBuffer::kMapThreshold);
    if (b.mapped()) EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.data()) % (std::uintptr_t(2) << 20), 0u);
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += b.data()[i];
    EXPECT_EQ(sum, 0u);
    b.data()[n - 1] = 7;  // the last byte is writable
    EXPECT_EQ(b.data()[n - 1], 7);
  }
  ByteBuffer none;
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.data(), nullptr);
}

TEST(ByteBuffer, ACopyHoldsTheSameBytesAndIsIndependent) {
  for (std::size_t n : {std::size_t(1000), (std::size_t(40) << 20) + 17}) {  // heap; mapped, several copy chunks
    SCOPED_TRACE(n);
    ByteBuffer a(n);
    for (std::size_t i = 0; i < n; ++i) a.data()[i] = static_cast<std::uint8_t>(i * 2654435761u >> 13);
    ByteBuffer b(a);
    ASSERT_EQ(b.size(), n);
    EXPECT_NE(b.data(), a.data());
    EXPECT_TRUE(std::equal(a.data(), a.data() + n, b.data()));
    b.data()[n / 2] ^= 0xFF;
    EXPECT_NE(a.data()[n / 2], b.data()[n / 2]);
  }
}

TEST(ByteBuffer, VolumeCopiesShareUntilWritten) {
  Volume v(VoxelType::U16, {300, 200, 50});  // 6 MB: a mapped buffer
  EXPECT_TRUE(v.sharedBytes()->mapped());
  EXPECT_EQ(v.raw(v.voxelCount() - 1), 0);
  v.setRaw(5, 1234);
  Volume c = v;
  EXPECT_EQ(static_cast<const Volume&>(c).bytes(), static_cast<const Volume&>(v).bytes());
  c.setRaw(5, 99);  // detaches c
  EXPECT_NE(static_cast<const Volume&>(c).bytes(), static_cast<const Volume&>(v).bytes());
  EXPECT_EQ(v.raw(5), 1234);
  EXPECT_EQ(c.raw(5), 99);
}
