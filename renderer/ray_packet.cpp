#include "renderer/ray_packet.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "renderer/avx2_region.h"

// The kernel twice (renderer/ray_packet_kernel.inc): baseline x86-64, and AVX2 for the CPUs
// that have it. Both builds do the same IEEE operations lane by lane (no FMA: the project
// compiles with -ffp-contract=off, and the AVX2 build enables AVX2 only, not FMA), so they
// give the same floats (tests/test_ray_packets.cpp). Only always-inlined helpers take or
// return 32-byte vectors, so no such vector crosses a call: GCC's note on the ABI of such
// calls (-Wpsabi) does not apply and is off for this file (renderer/CMakeLists.txt).
namespace tcvol::traversal_detail {

#define TCVOL_PACKET_NS portable
#define TCVOL_PACKET_AVX2 0
#include "renderer/ray_packet_kernel.inc"
#undef TCVOL_PACKET_NS
#undef TCVOL_PACKET_AVX2

#if defined(__x86_64__) || defined(__i386__)
TCVOL_AVX2_BEGIN
#define TCVOL_PACKET_NS avx2
#define TCVOL_PACKET_AVX2 1
#include "renderer/ray_packet_kernel.inc"
#undef TCVOL_PACKET_NS
#undef TCVOL_PACKET_AVX2
TCVOL_AVX2_END
#endif

bool packetAvx2Available() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

void castOptimalPacket(const Frame& F, bool shading, bool u16, bool avx2, PacketRays& rays, Counts& cnt) {
#if defined(__x86_64__) || defined(__i386__)
  if (avx2) return avx2::cast(F, shading, u16, rays, cnt);
#endif
  portable::cast(F, shading, u16, rays, cnt);
}

}  // namespace tcvol::traversal_detail
