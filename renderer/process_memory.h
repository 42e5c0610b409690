#pragma once
// The process's resident memory as the OS counts it, for the memory report and its test.
#include <cstddef>

namespace tcvol {

// Resident set size now and its peak so far (bytes); 0 where the OS does not say.
std::size_t residentBytes();
std::size_t peakResidentBytes();

}  // namespace tcvol
