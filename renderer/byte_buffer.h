#pragma once
// The storage of a volume's voxels and of a grid's codes (docs/renderer.md, "Storage"): a
// fixed-size block of bytes that reads as zeros until written, without the program writing
// those zeros. A large buffer is mapped straight from the kernel (its pages are zero on first
// touch, so no pass clears it, and a reader's first write is the only touch) and, on Linux,
// aligned to and advised for 2 MiB pages: a 1 GiB volume then costs 512 page faults, not
// 262144, and every later pass over it far fewer TLB misses (README, "Opening a large volume").
// A small buffer comes from the heap, zeroed by calloc.
#include <cstddef>
#include <cstdint>
#include <memory>

namespace tcvol {

class ByteBuffer {
 public:
  ByteBuffer() = default;
  // `n` zero bytes. Throws std::bad_alloc when the memory cannot be had.
  explicit ByteBuffer(std::size_t n);
  ~ByteBuffer();
  ByteBuffer(const ByteBuffer& other);  // a copy of the bytes (parallel for large buffers)
  ByteBuffer& operator=(const ByteBuffer&) = delete;

  std::uint8_t* data() { return data_; }
  const std::uint8_t* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // True when the bytes are a kernel mapping (large buffers), false for heap ones.
  bool mapped() const { return mapLength_ != 0; }

  // Buffers of at least this many bytes are mapped, smaller ones come from the heap.
  static constexpr std::size_t kMapThreshold = std::size_t(4) << 20;

 private:
  std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  void* mapBase_ = nullptr;  // the mapping (data_ lies inside it, 2 MiB-aligned)
  std::size_t mapLength_ = 0;
};

}  // namespace tcvol
