// Ray packets (renderer/ray_packet.h): a packet of 8 rays gives each ray bitwise the pixel the
// one-ray path gives it, with the same sample counts, in both builds of the kernel (portable
// and, where the CPU has it, AVX2), for any thread count; frames the packet path does not
// take are cast one ray at a time.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "renderer/fast_renderer.h"
#include "renderer/ray_packet.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

// The packet choice is read from TCVOL_PACKETS by the renderer (renderer/fast_renderer.cpp);
// this sets it for one render and restores the previous value.
struct PacketsEnv {
  std::string old;
  bool had = false;
  explicit PacketsEnv(const char* value) {
    if (const char* e = std::getenv("TCVOL_PACKETS")) old = e, had = true;
    if (value) setenv("TCVOL_PACKETS", value, 1);
    else unsetenv("TCVOL_PACKETS");
  }
  ~PacketsEnv() {
    if (had) setenv("TCVOL_PACKETS", old.c_str(), 1);
    else unsetenv("TCVOL_PACKETS");
  }
};

struct Scene {
  Volume vol;
  std::unique_ptr<FastRenderer> fast;
  Scene(Volume v, const TransferFunction& tf) : vol(std::move(v)) {
    fast = std::make_unique<FastRenderer>(std::make_shared<Grid>(normalisedGrid(vol)));
    fast->setTransferFunction(tf);
  }
  // A built-in with its preset (the phantom has none of its own: the grey ramp).
  explicit Scene(const std::string& name)
      : Scene(makeBuiltin(name), TransferFunction::fromSpec(name == "phantom" ? "grey-ramp" : name)) {}
  // packets: TCVOL_PACKETS's value (nullptr: unset, the default choice).
  Image render(const Settings& s, const char* packets, FrameStats& st) {
    PacketsEnv env(packets);
    Image img;
    st = fast->render(s, Camera::make(s.camera, vol.halfExtent(), s.width, s.height), img);
    return img;
  }
};

void expectSameCounts(const FrameStats& a, const FrameStats& b, const std::string& what) {
  EXPECT_EQ(a.samples, b.samples) << what;
  EXPECT_EQ(a.samplesNeeded, b.samplesNeeded) << what;
  EXPECT_EQ(a.castPixels, b.castPixels) << what;
  EXPECT_EQ(a.viablePixels, b.viablePixels) << what;
}

const CameraParams kViews[] = {{0, 0, 0, 1, 0, 0},        {90, 0, 0, 1, 0, 0},   {180, 0, 0, 1, 0, 0},
                               {0, 90, 0, 1, 0, 0},       {0, -90, 0, 1, 0, 0},  {45, 35.26, 0, 1, 0, 0},
                               {-120, -30, 20, 1.3, 2, 1}, {200, 60, -45, 1, 0, 0}, {30, 20, 0, 3.5, -3, 2}};

// Every view, shaded and not, ERT on and off, adaptive depth on (the default threshold and a
// large one that lerps most samples) and off, fast (empty-space skipping on) and brute force,
// 1 and 2 threads: the packet image and counts equal the one-ray path's, for both builds.
// preintegrate: the same with pre-integrated classification (renderer/preintegration.h), at
// the default step and at 1 L0.
void checkScene(Scene& sc, const std::string& name, bool preintegrate = false) {
  const bool avx2 = traversal_detail::packetAvx2Available();
  int i = 0;
  for (const CameraParams& v : kViews) {
    for (int variant = 0; variant < 4; ++variant) {
      Settings s;  // the defaults: optimal interpolation, adaptive depth, empty skipping, SIMD
      s.width = 45;  // not a multiple of the 8 lanes: the last packet of a row is partial
      s.height = 37;
      s.camera = v;
      s.shading = (variant & 1) != 0;
      s.ert = (i % 3 == 0) ? 1.0 : 0.99;
      s.threads = 1 + (i % 2);
      if (variant == 2) s.adaptiveDepth = false;
      if (variant == 3) s.densityThreshold = 0.3;
      if (i % 4 == 3) s.mode = RenderMode::Brute;
      if (i % 5 == 4) s.emptySkip = false;
      s.preintegrate = preintegrate;
      if (preintegrate && i % 2 == 1) s.step = 1;
      ++i;
      const std::string what = name + " view " + std::to_string(i) + " variant " + std::to_string(variant);
      FrameStats one, portable, best;
      const Image ref = sc.render(s, "off", one);
      EXPECT_EQ(one.packetRays, 0u) << what;
      const Image a = sc.render(s, "portable", portable);
      EXPECT_TRUE(test::identical(a, ref)) << what << " (portable)";
      expectSameCounts(portable, one, what + " (portable)");
      EXPECT_EQ(portable.packetRays, portable.castPixels) << what;
      EXPECT_GT(portable.packetRays, 0u) << what;
      const Image b = sc.render(s, nullptr, best);
      EXPECT_TRUE(test::identical(b, ref)) << what << (avx2 ? " (AVX2)" : " (portable, no AVX2)");
      expectSameCounts(best, one, what + " (default)");
      EXPECT_EQ(best.packetRays, avx2 ? best.castPixels : 0u) << what;  // the default: packets only with AVX2
      // Without --simd the frame is cast one ray at a time.
      Settings scalar = s;
      scalar.simd = false;
      FrameStats sst;
      EXPECT_TRUE(test::identical(sc.render(scalar, nullptr, sst), ref)) << what << " (simd off)";
      EXPECT_EQ(sst.packetRays, 0u) << what;
    }
  }
}

class PacketsPerDataset : public ::testing::TestWithParam<std::string> {};

TEST_P(PacketsPerDataset, PacketPixelsEqualOneRayPixelsBitForBit) {
  Scene sc(GetParam());
  checkScene(sc, GetParam());
}

TEST_P(PacketsPerDataset, PreintegratedPacketPixelsEqualOneRayPixelsBitForBit) {
  Scene sc(GetParam());
  checkScene(sc, GetParam() + " pre-integrated", true);
}

INSTANTIATE_TEST_SUITE_P(Builtins, PacketsPerDataset, ::testing::Values("efield", "marschner-lobb", "spheres", "phantom"));

// 16-bit codes: a u16 volume with its type's window keeps 16-bit codes (renderer/grid.h).
TEST(RayPackets, SixteenBitCodesEqualOneRayPixels) {
  Volume src = makeBuiltin("efield");
  Volume vol(VoxelType::U16, src.dims());
  for (std::size_t i = 0; i < src.voxelCount(); ++i)
    vol.setRaw(i, src.raw(i) * 257.0 + static_cast<double>(i % 7));  // every code distinct in its low bits
  Scene sc(std::move(vol), TransferFunction::fromSpec("efield"));
  ASSERT_EQ(sc.fast->grid().code, VoxelCode::U16);
  checkScene(sc, "efield-u16");
  checkScene(sc, "efield-u16 pre-integrated", true);
}

// Grids of 2 and 3 voxels along an axis: the gradient's corner faces take their border path
// there (under ASan this also checks that no lane reads outside the codes).
TEST(RayPackets, TinyGridsEqualOneRayPixels) {
  for (const Dims& d : {Dims{3, 3, 3}, Dims{2, 5, 7}, Dims{9, 4, 3}}) {
    Volume vol(VoxelType::U8, d);
    std::uint32_t x = 12345;
    for (std::size_t i = 0; i < vol.voxelCount(); ++i) {
      x = x * 1103515245u + 12345u;
      vol.setRaw(i, static_cast<double>((x >> 16) & 255u));
    }
    vol.updateStatistics();
    Scene sc(std::move(vol), TransferFunction::fromSpec("grey-ramp"));
    const std::string name = "tiny " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
    checkScene(sc, name);
    checkScene(sc, name + " pre-integrated", true);
  }
}

// A grid of noisy codes (a fixed LCG), the extremes 0 and the type's top frequent.
template <class T>
std::vector<T> packetTestCodes(std::size_t count, std::uint32_t seed) {
  std::vector<T> c(count);
  std::uint32_t x = seed;
  for (std::size_t i = 0; i < count; ++i) {
    x = x * 1103515245u + 12345u;
    const std::uint32_t r = x >> 8;
    const T top = static_cast<T>(~T(0));
    c[i] = (r % 11 == 0) ? T(0) : (r % 13 == 0) ? top : static_cast<T>(r % (std::uint32_t(top) + 1u));
  }
  return c;
}

// Shaded frames zoomed onto the volume's faces, edges and corners of a noisy grid (every cell
// visible under the grey ramp), u8 and u16, adaptive depth off (every sample trilinear) and on:
// a packet's lanes straddle the border cells, whose gradients take the clamped one-sided
// differences, and the interior ones; packet pixels equal the one-ray pixels bit for bit in
// both builds.
TEST(RayPackets, ShadedGradientsAtVolumeEdgesEqualOneRayPixels) {
  const bool avx2 = traversal_detail::packetAvx2Available();
  const Dims d{19, 14, 11};
  for (const VoxelType type : {VoxelType::U8, VoxelType::U16}) {
    Volume vol(type, d);
    const std::size_t count = vol.voxelCount();
    if (type == VoxelType::U8) {
      const auto c = packetTestCodes<std::uint8_t>(count, 31u);
      for (std::size_t i = 0; i < count; ++i) vol.setRaw(i, c[i]);
    } else {
      const auto c = packetTestCodes<std::uint16_t>(count, 32u);
      for (std::size_t i = 0; i < count; ++i) vol.setRaw(i, c[i]);
    }
    vol.updateStatistics();
    const char* tname = type == VoxelType::U8 ? "u8" : "u16";
    Scene sc(std::move(vol), TransferFunction::fromSpec("grey-ramp"));
    ASSERT_EQ(sc.fast->grid().code, type == VoxelType::U8 ? VoxelCode::U8 : VoxelCode::U16) << tname;
    const CameraParams views[] = {{0, 0, 0, 3, 60, 40},     {0, 0, 0, 3, -60, -40},  {90, 0, 0, 2.5, 50, -30},
                                  {0, 90, 0, 3, -50, 45},  {33, 27, 0, 2.2, 40, 35}, {-150, -40, 10, 2.8, -45, 30},
                                  {0, 0, 0, 1, 0, 0},      {12, -8, 0, 4, 0, 0}};
    int i = 0;
    for (const CameraParams& v : views) {
      for (int variant = 0; variant < 3; ++variant) {
        Settings s;
        s.width = 61;
        s.height = 43;
        s.camera = v;
        s.shading = true;
        s.ert = 1.0;
        s.adaptiveDepth = variant != 0;
        if (variant == 2) s.densityThreshold = 0.3;
        s.preintegrate = i % 3 == 2;
        ++i;
        const std::string what = std::string(tname) + " edge view " + std::to_string(i) + " variant " + std::to_string(variant);
        FrameStats one, portable, best;
        const Image ref = sc.render(s, "off", one);
        EXPECT_GT(one.viablePixels, 0u) << what;
        EXPECT_TRUE(test::identical(sc.render(s, "portable", portable), ref)) << what << " (portable)";
        expectSameCounts(portable, one, what + " (portable)");
        EXPECT_GT(portable.packetRays, 0u) << what;
        EXPECT_TRUE(test::identical(sc.render(s, nullptr, best), ref)) << what << (avx2 ? " (AVX2)" : " (portable)");
        expectSameCounts(best, one, what + " (default)");
      }
    }
  }
}

// Frames the packet path does not take are cast one ray at a time, whatever the choice.
TEST(RayPackets, OtherFramesAreCastOneRayAtATime) {
  Scene sc("spheres");
  Settings base;
  base.width = base.height = 32;
  base.camera = {30, 20, 0, 1, 0, 0};
  auto check = [&](const Settings& s, const char* what) {
    FrameStats st;
    sc.render(s, "portable", st);
    EXPECT_GT(st.castPixels, 0u) << what;
    EXPECT_EQ(st.packetRays, 0u) << what;
  };
  Settings s = base;
  s.optimalInterpolation = false;
  check(s, "plain lattice");
  s.composite = Composite::Mip;
  check(s, "MIP on the plain lattice");
  s = base;
  FrameStats st;
  sc.render(base, "portable", st);
  EXPECT_EQ(st.packetRays, st.castPixels);
}

// Adaptive image sampling casts its region corners, and the pixels whose corners differ, in
// packets too: every region side, colour threshold, view and thread count gives the one-ray
// image bit for bit with the same counts, every cast pixel in a packet, and (with a threshold
// above 0) fewer cast pixels than viable ones.
TEST(RayPackets, AdaptiveImageSamplingEqualsOneRayPixels) {
  const bool avx2 = traversal_detail::packetAvx2Available();
  for (const char* name : {"spheres", "marschner-lobb", "efield"}) {
    Scene sc(name);
    int i = 0;
    for (const CameraParams& v : kViews) {
      for (const int region : {2, 3, 5}) {
        Settings s;
        s.width = 45;  // neither a multiple of the lanes nor of the regions' step
        s.height = 38;
        s.camera = v;
        s.imageRegion = region;
        s.colorThreshold = (i % 3 == 0) ? 0.0 : (i % 3 == 1) ? 0.03 : 0.2;
        s.shading = i % 2 == 1;
        s.threads = 1 + (i / 2) % 2;
        s.preintegrate = i % 7 == 6;
        ++i;
        const std::string what = std::string(name) + " view " + std::to_string(i) + " region " + std::to_string(region) +
                                 " threshold " + std::to_string(s.colorThreshold);
        FrameStats one, portable, best;
        const Image ref = sc.render(s, "off", one);
        EXPECT_EQ(one.packetRays, 0u) << what;
        EXPECT_TRUE(test::identical(sc.render(s, "portable", portable), ref)) << what << " (portable)";
        expectSameCounts(portable, one, what + " (portable)");
        EXPECT_EQ(portable.packetRays, portable.castPixels) << what;
        EXPECT_GT(portable.packetRays, 0u) << what;
        if (s.colorThreshold > 0) {
          EXPECT_LT(portable.castPixels, portable.viablePixels) << what;
        }
        EXPECT_TRUE(test::identical(sc.render(s, nullptr, best), ref)) << what << (avx2 ? " (AVX2)" : " (portable)");
        expectSameCounts(best, one, what + " (default)");
        EXPECT_EQ(best.packetRays, avx2 ? best.castPixels : 0u) << what;
      }
    }
  }
}

// Clip regions (renderer/clip_region.h) in packets: a crop box, an oblique plane and both, every
// view, shaded and not, adaptive depth on (the lanes cut inside a layer interval take that
// interval's layer sample, as one ray does) and off, pre-integrated and not, ERT on and off,
// empty skipping on and off, 1 and 2 threads: the one-ray image and counts bit for bit.
TEST(RayPackets, ClipRegionsEqualOneRayPixels) {
  const bool avx2 = traversal_detail::packetAvx2Available();
  ClipRegion box;
  box.lo = {0.12, 0.27, 0.0};
  box.hi = {0.71, 1.0, 0.83};
  ClipRegion oblique;
  oblique.planeCount = 1;
  oblique.planes[0] = {unitNormal({1, 2, -1.5}), 0.37};
  ClipRegion both = box;
  both.planeCount = 2;
  both.planes[0] = {unitNormal({-0.3, 1, 0.2}), 0.9};
  both.planes[1] = {unitNormal({0.1, -0.2, 1}), 1.3};
  for (const char* name : {"spheres", "efield", "marschner-lobb"}) {
    Scene sc(name);
    int i = 0;
    for (const CameraParams& v : kViews) {
      for (const ClipRegion* clip : {&box, &oblique, &both}) {
        Settings s;
        s.width = 45;
        s.height = 37;
        s.camera = v;
        s.clip = *clip;
        s.shading = i % 2 == 1;
        s.adaptiveDepth = i % 5 != 4;
        s.preintegrate = i % 4 == 2;
        s.ert = (i % 3 == 0) ? 1.0 : 0.99;
        s.emptySkip = i % 7 != 6;
        s.threads = 1 + (i / 2) % 2;
        ++i;
        const std::string what = std::string(name) + " view " + std::to_string(i);
        FrameStats one, portable, best;
        const Image ref = sc.render(s, "off", one);
        EXPECT_EQ(one.packetRays, 0u) << what;
        EXPECT_GT(one.castPixels, 0u) << what;
        EXPECT_TRUE(test::identical(sc.render(s, "portable", portable), ref)) << what << " (portable)";
        expectSameCounts(portable, one, what + " (portable)");
        EXPECT_EQ(portable.packetRays, portable.castPixels) << what;
        EXPECT_TRUE(test::identical(sc.render(s, nullptr, best), ref)) << what << (avx2 ? " (AVX2)" : " (portable)");
        expectSameCounts(best, one, what + " (default)");
      }
    }
  }
}

// MIP and MinIP in packets (castExtremePacket): the built-ins under their presets and a noisy
// u8 / u16 grid under a grey window with opacity everywhere (no empty blocks: the bricks that
// cannot beat a lane's extreme are what it skips), every view, clipped and not, empty
// skipping on and off (off: no brick skipping either), 1 and 2 threads: the one-ray image and
// counts bit for bit, every cast pixel in a packet.
TEST(RayPackets, MipAndMinIpEqualOneRayPixels) {
  const bool avx2 = traversal_detail::packetAvx2Available();
  std::vector<std::pair<std::string, std::unique_ptr<Scene>>> scenes;
  for (const char* name : {"efield", "spheres", "marschner-lobb"}) scenes.emplace_back(name, std::make_unique<Scene>(name));
  const TransferFunction window(std::vector<TfPoint>{{0, 0.2, 0.4, 0.6, 0.05}, {1, 1, 0.9, 0.8, 0.05}});
  for (const VoxelType type : {VoxelType::U8, VoxelType::U16}) {
    Volume vol(type, {23, 19, 17});
    const std::size_t count = vol.voxelCount();
    if (type == VoxelType::U8) {
      const auto c = packetTestCodes<std::uint8_t>(count, 41u);
      for (std::size_t i = 0; i < count; ++i) vol.setRaw(i, c[i] / 2 + (i % 23) * 5);  // a ramp along x under the noise
    } else {
      const auto c = packetTestCodes<std::uint16_t>(count, 42u);
      for (std::size_t i = 0; i < count; ++i) vol.setRaw(i, c[i] / 2 + (i % 23) * 1400);
    }
    vol.updateStatistics();
    scenes.emplace_back(type == VoxelType::U8 ? "noisy-u8" : "noisy-u16", std::make_unique<Scene>(std::move(vol), window));
  }
  for (auto& [name, sc] : scenes) {
    int i = 0;
    for (const CameraParams& v : kViews) {
      for (const Composite comp : {Composite::Mip, Composite::MinIp}) {
        Settings s;
        s.width = 45;
        s.height = 37;
        s.camera = v;
        s.composite = comp;
        s.threads = 1 + i % 2;
        s.emptySkip = i % 5 != 4;
        if (i % 3 == 1) {
          s.clip.lo = {0.1, 0.15, 0};
          s.clip.hi = {1, 0.8, 0.9};
          s.clip.planeCount = 1;
          s.clip.planes[0] = {unitNormal({0.3, -1, 0.4}), 0.6};
        }
        ++i;
        const std::string what = name + (comp == Composite::Mip ? " mip" : " minip") + " view " + std::to_string(i);
        FrameStats one, portable, best;
        const Image ref = sc->render(s, "off", one);
        EXPECT_EQ(one.packetRays, 0u) << what;
        EXPECT_GT(one.castPixels, 0u) << what;
        EXPECT_TRUE(test::identical(sc->render(s, "portable", portable), ref)) << what << " (portable)";
        expectSameCounts(portable, one, what + " (portable)");
        EXPECT_EQ(portable.packetRays, portable.castPixels) << what;
        EXPECT_TRUE(test::identical(sc->render(s, nullptr, best), ref)) << what << (avx2 ? " (AVX2)" : " (portable)");
        expectSameCounts(best, one, what + " (default)");
      }
    }
  }
}

}  // namespace
