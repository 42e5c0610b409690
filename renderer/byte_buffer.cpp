#include "renderer/byte_buffer.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

#include "renderer/huge_pages.h"
#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
}

ByteBuffer::ByteBuffer(std::size_t n) : size_(n) {
  if (n == 0) return;
  if (n < kMapThreshold) {
    data_ = static_cast<std::uint8_t*>(std::calloc(n, 1));
    if (!data_) throw std::bad_alloc();
    return;
  }
  // Map one huge page more than needed, keep the aligned part, give the ends back.
  const std::size_t length = (n + kHugePage - 1) / kHugePage * kHugePage;
  if (length < n || length + kHugePage < length) throw std::bad_alloc();
  void* p = ::mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t aligned = (base + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > base) ::munmap(p, aligned - base);
  const std::size_t tail = base + length + kHugePage - (aligned + length);
  if (tail > 0) ::munmap(reinterpret_cast<void*>(aligned + length), tail);
  mapBase_ = reinterpret_cast<void*>(aligned);
  mapLength_ = length;
  adviseHugePages(mapBase_, mapLength_);  // renderer/huge_pages.h
  data_ = static_cast<std::uint8_t*>(mapBase_);
}

ByteBuffer::~ByteBuffer() {
  if (mapLength_) ::munmap(mapBase_, mapLength_);
  else std::free(data_);
}

ByteBuffer::ByteBuffer(const ByteBuffer& other) : ByteBuffer(other.size_) {
  const std::size_t chunk = std::size_t(16) << 20;
  const std::int64_t chunks = static_cast<std::int64_t>((size_ + chunk - 1) / chunk);
  ParallelGuard guard("buffer.copy");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(static) if (chunks > 1)
  for (std::int64_t c = 0; c < chunks; ++c) guard.run([&] {
    const std::size_t at = static_cast<std::size_t>(c) * chunk;
    std::memcpy(data_ + at, other.data_ + at, std::min(chunk, size_ - at));
  });
  guard.rethrow();
}

}  // namespace tcvol
