// The ranks' collective failure check (parallel/ranks.h) and IceT's ordered compositing of
// premultiplied partials (parallel/icet_compositor.h). A binary of its own, run by ctest under
// mpirun with 1 to 4 ranks (tests/CMakeLists.txt); main() below brings MPI up.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "parallel/icet_compositor.h"
#include "parallel/ranks.h"

using namespace tcvol;

namespace {

Ranks* gRanks = nullptr;

// Rank r's partial: a premultiplied layer that varies by pixel and rank (some pixels
// transparent, some opaque), the same on every rank for a given r.
Image layer(int r, int w, int h) {
  Image img(w, h);
  std::mt19937 rng(static_cast<unsigned>(1000 + r));
  std::uniform_real_distribution<float> u(0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      float a = u(rng);
      if ((x + r) % 5 == 0) a = 0;        // nothing in this part
      if ((y + 2 * r) % 7 == 0) a = 1;    // opaque
      for (int k = 0; k < 3; ++k) p[k] = a * u(rng);
      p[3] = a;
    }
  return img;
}

// "over", front to back, then the background: what the compositor must give.
Image expected(const std::vector<int>& order, int w, int h, const float bg[3], bool quantise) {
  Image acc(w, h);
  auto q = [&](float v) { return quantise ? std::round(255.f * v) / 255.f : v; };
  for (int r : order) {
    const Image l = layer(r, w, h);
    for (std::size_t i = 0; i < acc.rgba.size(); i += 4) {
      const float t = 1.f - acc.rgba[i + 3];
      for (int k = 0; k < 4; ++k) acc.rgba[i + k] += t * q(l.rgba[i + k]);
    }
  }
  for (std::size_t i = 0; i < acc.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k) acc.rgba[i + k] += (1.f - acc.rgba[i + 3]) * bg[k];
  return acc;
}

void checkComposite(CompositeFormat format, const std::vector<int>& order, int w, int h, float tol) {
  const float bg[3] = {0.25f, 0.5f, 1.f};
  IceTCompositor c(format);
  Image out;
  c.composite(layer(gRanks->rank(), w, h), order, bg, out);
  if (gRanks->rank() != 0) {
    EXPECT_TRUE(out.rgba.empty());
    return;
  }
  ASSERT_EQ(out.width, w);
  ASSERT_EQ(out.height, h);
  const Image e = expected(order, w, h, bg, format == CompositeFormat::U8);
  float worst = 0;
  for (std::size_t i = 0; i < e.rgba.size(); ++i) worst = std::max(worst, std::abs(out.rgba[i] - e.rgba[i]));
  EXPECT_LE(worst, tol) << "ranks " << gRanks->size() << ", strategy " << c.strategyName();
}

}  // namespace

TEST(IceTCompositor, BlendsFloatPartialsInTheGivenOrder) {
  const int n = gRanks->size();
  std::vector<int> forward(n), backward(n), shuffled(n);
  std::iota(forward.begin(), forward.end(), 0);
  backward.assign(forward.rbegin(), forward.rend());
  shuffled = forward;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(3));
  for (const auto* order : {&forward, &backward, &shuffled}) {
    checkComposite(CompositeFormat::Float, *order, 37, 23, 2e-6f);
    checkComposite(CompositeFormat::Float, *order, 8, 64, 2e-6f);  // a second size on the same context
  }
}

TEST(IceTCompositor, BlendsOrderDependently) {
  // The test above would pass with an order-blind compositor only if the orders gave the
  // same image: they do not, by more than its tolerance.
  if (gRanks->size() < 2) GTEST_SKIP() << "one rank has one order";
  const int n = gRanks->size();
  std::vector<int> forward(n);
  std::iota(forward.begin(), forward.end(), 0);
  std::vector<int> backward(forward.rbegin(), forward.rend());
  const float bg[3] = {0, 0, 0};
  const Image a = expected(forward, 37, 23, bg, false), b = expected(backward, 37, 23, bg, false);
  float worst = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(a.rgba[i] - b.rgba[i]));
  EXPECT_GT(worst, 0.05f);
}

TEST(IceTCompositor, BlendsEightBitPartials) {
  const int n = gRanks->size();
  std::vector<int> backward(n);
  std::iota(backward.rbegin(), backward.rend(), 0);
  // IceT blends the bytes with its own rounding: within one step of 8 bits per layer.
  checkComposite(CompositeFormat::U8, backward, 37, 23, (n + 1) / 255.f);
}

TEST(Ranks, OneFailingRankStopsEveryRankWithItsMessage) {
  const int n = gRanks->size(), last = n - 1;
  try {
    gRanks->step([&] {
      if (gRanks->rank() == last) throw Error("part unreadable");
    });
    FAIL() << "no rank failure reported on rank " << gRanks->rank();
  } catch (const RankFailure& e) {
    const std::string want = n == 1 ? "part unreadable" : "rank " + std::to_string(last) + " of " + std::to_string(n) + ": part unreadable";
    EXPECT_EQ(std::string(e.what()), want);
  }
  // The ranks are in step afterwards: a successful step passes on every rank.
  EXPECT_NO_THROW(gRanks->step([] {}));
}

TEST(Ranks, TheSameFailureOnEveryRankIsReportedOnce) {
  try {
    gRanks->step([] { throw std::bad_alloc(); });
    FAIL();
  } catch (const RankFailure& e) {
    EXPECT_EQ(std::string(e.what()), "out of memory");
  }
}

TEST(Ranks, CollectivesAgree) {
  const int n = gRanks->size(), r = gRanks->rank();
  EXPECT_EQ(gRanks->max(r), n - 1);
  EXPECT_EQ(gRanks->sum(1), n);
  const auto all = gRanks->gather(10.0 * r);
  if (r == 0) {
    ASSERT_EQ(all.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) EXPECT_EQ(all[i], 10.0 * i);
  } else {
    EXPECT_TRUE(all.empty());
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  Ranks ranks;
  gRanks = &ranks;
  // Every rank reports (a failure on rank 2 shows there), and every rank's failures count
  // in each rank's exit status.
  const int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
  const int anyFailed = ranks.max(failed) > 0 ? 1 : 0;
  return anyFailed;
}
