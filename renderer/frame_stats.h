#pragma once
// What one frame cost: returned by every renderer, read by the controller, the bench and the UI.
#include <cstdint>

namespace tcvol {

struct FrameStats {
  double ms = 0;            // wall time of the whole frame
  double classifyMs = 0;    // TF structures built on the frame's thread before it, when the TF
                            // changed (0 when they are prepared in the background: lod/preparation.h)
  double projectionMs = 0;  // boundary cells -> Zn / Zf
  double traversalMs = 0;   // ray casting of viable pixels
  double traversalBusyMs = 0;  // summed over the traversal's threads: time spent casting rows;
                               // threads x traversalMs minus this is the time they waited
  double predictedMs = 0;   // what the controller expected (0 without one)
  std::uint64_t samples = 0;        // samples taken: values interpolated
  std::uint64_t samplesNeeded = 0;  // lattice samples in non-empty cells before termination
                                    // (with empty-cell skipping off: every sample visited)
  std::uint64_t viablePixels = 0;   // pixels whose [Zn, Zf] is not empty
  std::uint64_t castPixels = 0;     // pixels whose ray was cast (adaptive image sampling casts fewer)
  std::uint64_t boundaryCells = 0;  // boundary cells projected
  std::uint64_t packetRays = 0;     // of castPixels, those cast in ray packets (renderer/ray_packet.h)
  int level = 0;

  // Accumulation, for the views of a stereo frame: every time and count summed, the level
  // of the last frame added.
  FrameStats& operator+=(const FrameStats& f) {
    ms += f.ms;
    classifyMs += f.classifyMs;
    projectionMs += f.projectionMs;
    traversalMs += f.traversalMs;
    traversalBusyMs += f.traversalBusyMs;
    predictedMs += f.predictedMs;
    samples += f.samples;
    samplesNeeded += f.samplesNeeded;
    viablePixels += f.viablePixels;
    castPixels += f.castPixels;
    boundaryCells += f.boundaryCells;
    packetRays += f.packetRays;
    level = f.level;
    return *this;
  }
  // One of n equal shares of a sum: times divided, counts divided and truncated.
  FrameStats share(int n) const {
    FrameStats s = *this;
    const auto u = static_cast<std::uint64_t>(n);
    s.ms /= n;
    s.classifyMs /= n;
    s.projectionMs /= n;
    s.traversalMs /= n;
    s.traversalBusyMs /= n;
    s.predictedMs /= n;
    s.samples /= u;
    s.samplesNeeded /= u;
    s.viablePixels /= u;
    s.castPixels /= u;
    s.boundaryCells /= u;
    s.packetRays /= u;
    return s;
  }
};

}  // namespace tcvol
