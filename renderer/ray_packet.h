#pragma once
// Ray packets (docs/renderer.md, "Ray packets"): with optimal interpolation every ray of a
// parallel projection has its samples on the same voxel-layer lattice (sample n of every ray
// lies at layer coordinate n / m along the reference axis), so 8 adjacent rays of a pixel row
// step through n together: the layer, the sample's place in its layer interval and the
// empty-distance layer are shared, and each lane keeps its own [nFirst, nLast], early
// termination, empty-space jumps and adaptive-depth layer samples as lane masks. Per lane
// the operations and their order are those of the one-ray path (renderer/traversal.cpp,
// castOptimal), so a pixel is bitwise the same whichever path, packet grouping or thread
// cast it (tests/test_ray_packets.cpp).
//
// Two builds of the kernel: a portable one (baseline x86-64, GCC vector extensions, which the
// compiler lowers to SSE2) and one compiled for AVX2, chosen at run time where the CPU has it.
#include <glm/vec3.hpp>

#include "renderer/traversal_kernels.h"

namespace tcvol::traversal_detail {

constexpr int kPacketLanes = 8;

// The rays of one packet: lane l is cast when live[l], from o[l] over [tLo[l], tHi[l]]
// (already clipped to the box); acc[l] is its result.
struct PacketRays {
  bool live[kPacketLanes] = {};
  glm::dvec3 o[kPacketLanes];
  double tLo[kPacketLanes] = {}, tHi[kPacketLanes] = {};
  Accum acc[kPacketLanes];
};

// Whether the CPU runs the AVX2 build of the kernel.
bool packetAvx2Available();

// Casts the live lanes of `rays` on the optimal lattice (the frames the packet path takes;
// the plain lattice is cast one ray at a time): front-to-back compositing, or MIP / MinIP
// (F.composite), within F's clip region. u16: the grid's code type; avx2: the AVX2 build
// (only where packetAvx2Available()).
void castOptimalPacket(const Frame& F, bool shading, bool u16, bool avx2, PacketRays& rays, Counts& cnt);

}  // namespace tcvol::traversal_detail
