#pragma once
// 2 MiB pages for large blocks of memory (README, "Opening a large volume"): a block backed by
// them takes 1/512 of the page faults on its first touch, and later passes over it far fewer
// TLB misses; on the virtual machines tcvol was measured on, a pass that writes 1 GB on 4 KiB
// pages took seconds. Advice only: where the kernel has no such pages, nothing changes.
#include <cstddef>
#include <vector>

namespace tcvol {

// Advises the 2 MiB-aligned pages inside [p, p + n) for huge pages (Linux: MADV_HUGEPAGE).
void adviseHugePages(void* p, std::size_t n);

// v becomes n value-initialised elements whose fresh storage was advised before the first
// touch (the advice must come between the allocation and the zeros).
template <class T>
void assignOnHugePages(std::vector<T>& v, std::size_t n) {
  std::vector<T>().swap(v);
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  v.resize(n);
}

}  // namespace tcvol
