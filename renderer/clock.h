#pragma once
// The one clock for frame and build times: a steady clock read in milliseconds.
#include <chrono>

namespace tcvol {

using Clock = std::chrono::steady_clock;

// Milliseconds from t0 to now.
inline double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace tcvol
