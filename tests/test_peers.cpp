// Peer plumbing (quoting, discovery) and, where the peers are installed, each peer end to end.
#include <gtest/gtest.h>

#include "bench/orbit.h"
#include "bench/peers.h"
#include "io/builtin_datasets.h"
#include "renderer/metrics.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol::bench;

TEST(Peers, ShellQuoting) {
  EXPECT_EQ(shellQuote("plain"), "'plain'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote("a b;rm -rf /"), "'a b;rm -rf /'");
}

TEST(Peers, MissingPeersAreNotFound) {
  EXPECT_EQ(findVolpackPeer("/nonexistent/tcvol-peer-volpack"), "");
  EXPECT_EQ(findVtkPython("/nonexistent/python3"), "");
}

namespace {

// Our reference for orbit view i of efield at elevation 20.
tcvol::Image efieldReference(const tcvol::Volume& vol, const tcvol::TransferFunction& tf, const tcvol::CameraParams& view,
                             int size, bool shading) {
  tcvol::ReferenceRenderer ref(vol);
  tcvol::Settings s;
  s.mode = tcvol::RenderMode::Reference;
  s.width = s.height = size;
  s.camera = view;
  s.shading = shading;
  s.threads = 2;
  tcvol::Image img;
  ref.render(s, tcvol::Camera::make(view, vol.halfExtent(), size, size), tf, img);
  return img;
}

tcvol::Image mirrored(const tcvol::Image& a) {
  tcvol::Image b(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 4; ++c) b.pixel(x, y)[c] = a.pixel(a.width - 1 - x, a.height - 1 - y)[c];
  return b;
}

}  // namespace

// The peers end to end, when installed: run, read back, and match our reference in our
// camera convention (a mirrored or flipped image would lose many dB).
TEST(Peers, VolpackPeerEndToEnd) {
  const std::string exe = findVolpackPeer("");
  if (exe.empty()) GTEST_SKIP() << "tcvol-peer-volpack not built";
  tcvol::Volume vol = tcvol::makeBuiltin("efield");
  tcvol::TransferFunction tf = tcvol::TransferFunction::fromSpec("efield");
  const std::string dir = (tcvol::test::outputDir() / "peer-volpack").string();
  PeerOutput po = runVolpackPeer(exe, "builtin:efield", "efield", 64, 64, 20, 4, {0, 2}, true, 0.98, dir);
  ASSERT_TRUE(po.ran) << po.note;
  EXPECT_GT(po.medianMs, 0);
  EXPECT_GE(po.p90Ms, po.medianMs);
  EXPECT_EQ(po.threads, 1);
  ASSERT_EQ(po.images.size(), 2u);
  auto orbit = orbitViews(4, 20);
  for (int i : {0, 2}) {
    tcvol::Image ref = efieldReference(vol, tf, orbit[i], 64, true);
    EXPECT_TRUE(tcvol::test::psnrAtLeast(po.images.at(i), ref, 38, "peer-volpack-" + std::to_string(i)));
    EXPECT_GT(tcvol::compareImages(po.images.at(i), ref).psnr, tcvol::compareImages(mirrored(po.images.at(i)), ref).psnr + 6);
  }
}

TEST(Peers, VtkPeerEndToEnd) {
  const std::string py = findVtkPython("");
  if (py.empty()) GTEST_SKIP() << "no python3 with vtk";
  tcvol::Volume vol = tcvol::makeBuiltin("efield");
  tcvol::Grid grid = tcvol::normalisedGrid(vol);
  tcvol::TransferFunction tf = tcvol::TransferFunction::fromSpec("efield");
  auto orbit = orbitViews(4, 20);
  for (bool shading : {false, true}) {
    const std::string dir = (tcvol::test::outputDir() / (shading ? "peer-vtk-shaded" : "peer-vtk")).string();
    PeerOutput po = runVtkPeer(py, grid, tf, 64, 64, orbit, {1, 3}, shading, 0.5, 2, dir);
    ASSERT_TRUE(po.ran) << po.note;
    EXPECT_GT(po.medianMs, 0);
    EXPECT_EQ(po.threads, 2);
    ASSERT_EQ(po.images.size(), 2u);
    for (int i : {1, 3}) {
      tcvol::Image ref = efieldReference(vol, tf, orbit[i], 64, shading);
      const std::string tag = std::string("peer-vtk-") + (shading ? "shaded-" : "") + std::to_string(i);
      EXPECT_TRUE(tcvol::test::psnrAtLeast(po.images.at(i), ref, 40, tag));
      EXPECT_GT(tcvol::compareImages(po.images.at(i), ref).psnr, tcvol::compareImages(mirrored(po.images.at(i)), ref).psnr + 6);
    }
  }
}
