// The pre-integrated classification table (renderer/preintegration.h): its diagonal is the
// post-classified sample, its entries are segment integrals, it follows the TF and the step,
// and it stays finite and in range for every TF and step.
#include <cmath>

#include <gtest/gtest.h>

#include "renderer/preintegration.h"
#include "renderer/transfer_function.h"

using namespace tcvol;

namespace {

// A thin band of constant colour: opacity 0 outside [0.45, 0.55], peak 0.8 at 0.5.
TransferFunction thinBandTf() {
  return TransferFunction({{0, 0.2, 0.9, 0.3, 0}, {0.45, 0.2, 0.9, 0.3, 0}, {0.5, 0.2, 0.9, 0.3, 0.8},
                           {0.55, 0.2, 0.9, 0.3, 0}, {1, 0.2, 0.9, 0.3, 0}});
}

// The segment from sf to sb (length r L0) composited front to back in `steps` sub-steps of the
// exact TF (docs/rendering-model.md sections 2 and 5): {C r, C g, C b, A}.
std::array<double, 4> integrateSegment(const TransferFunction& tf, double sf, double sb, double r, int steps) {
  std::array<double, 4> acc{0, 0, 0, 0};
  for (int k = 0; k < steps; ++k) {
    const double v = sf + (k + 0.5) / steps * (sb - sf);
    const auto c = tf.eval(v);
    const double a = correctOpacity(c[3], r / steps);
    const double w = (1 - acc[3]) * a;
    for (int q = 0; q < 3; ++q) acc[q] += w * c[q];
    acc[3] += w;
  }
  return acc;
}

}  // namespace

TEST(Preintegration, DiagonalIsThePostClassifiedSample) {
  const TransferFunction tf = TransferFunction::fromSpec("spheres");
  for (double r : {0.4, 1.0, 2.5}) {
    TfTable t;
    t.build(tf, r);
    PreintegrationTable p;
    p.build(tf, r);
    const int sub = TfTable::kBins / p.size;
    for (int i = 0; i <= p.size; ++i) {
      const float* e = p.entry(i, i);
      const float* q = t.rgba.data() + static_cast<std::size_t>(i) * sub * 4;
      EXPECT_EQ(e[3], q[3]) << i;  // the same opacity correction, to the bit
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], q[3] * q[k], 1e-6f) << i << " " << k;
    }
  }
}

TEST(Preintegration, SegmentsThroughAThinBandMatchAFineIntegration) {
  const TransferFunction tf = thinBandTf();
  PreintegrationTable p;
  const int n = PreintegrationTable::kDefaultSize;
  // Node pairs: across the whole band both ways, from inside it, ending inside it, short ones.
  const int pairs[][2] = {{64, 192}, {192, 64}, {110, 150}, {128, 200}, {100, 128}, {118, 122}, {126, 127}, {0, n}};
  for (double r : {0.4, 1.0, 3.0}) {
    p.build(tf, r, n);
    for (auto& ij : pairs) {
      const double sf = static_cast<double>(ij[0]) / n, sb = static_cast<double>(ij[1]) / n;
      const auto want = integrateSegment(tf, sf, sb, r, 1000);
      const float* e = p.entry(ij[0], ij[1]);
      // Tolerance: the table integrates the TF's 4096-entry tabulation (control points
      // rounded to 1/4096) with trapezoids; 1000 sub-steps have their own midpoint error.
      EXPECT_NEAR(e[3], want[3], 2e-3) << "r " << r << " " << ij[0] << "->" << ij[1];
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], want[k], 2e-3) << "r " << r << " " << ij[0] << "->" << ij[1] << " c" << k;
    }
  }
  // Crossing the band at step 1 is far from either end's own (zero) sample: the point of the table.
  p.build(tf, 1.0, n);
  EXPECT_GT(p.entry(64, 192)[3], 0.05f);
  EXPECT_EQ(p.entry(64, 64)[3], 0.f);
  EXPECT_EQ(p.entry(192, 192)[3], 0.f);
}

TEST(Preintegration, RebuiltWhenTheTfOrTheStepChanges) {
  PreintegrationTable p;
  const TransferFunction a = thinBandTf(), b = TransferFunction::fromSpec("spheres");
  EXPECT_TRUE(p.ensure(a, 1.0));
  const float before = p.entry(64, 192)[3];
  EXPECT_FALSE(p.ensure(a, 1.0));  // same TF, same step: kept
  EXPECT_EQ(p.entry(64, 192)[3], before);
  EXPECT_TRUE(p.ensure(a, 0.5));  // the step
  EXPECT_LT(p.entry(64, 192)[3], before);
  EXPECT_TRUE(p.ensure(b, 0.5));  // the TF
  EXPECT_EQ(p.tfPoints, b.points());
  EXPECT_TRUE(p.ensure(b, 0.5, 128));  // the size
  EXPECT_EQ(p.size, 128);
  EXPECT_FALSE(p.ensure(b, 0.5, 128));
}

TEST(Preintegration, FiniteAndInRangeForExtremeTfsAndSteps) {
  const TransferFunction zero({{0, 1, 1, 1, 0}, {1, 1, 1, 1, 0}});
  const TransferFunction opaque({{0, 0.3, 0.6, 0.9, 1}, {1, 0.9, 0.6, 0.3, 1}});
  const TransferFunction spike({{0, 0, 0, 0, 0}, {0.5, 1, 0, 0, 1}, {1, 0, 0, 1, 0}});  // opaque at one value
  const TransferFunction ramp = TransferFunction::fromSpec("grey-ramp");  // reaches 1 at v = 1
  for (const TransferFunction* tf : {&zero, &opaque, &spike, &ramp, static_cast<const TransferFunction*>(nullptr)}) {
    const TransferFunction t = tf ? *tf : thinBandTf();
    for (double r : {1e-9, 1e-4, 0.4, 1.0, 1e3, 1e9}) {
      PreintegrationTable p;
      p.build(t, r, 64);
      for (int i = 0; i <= p.size; ++i)
        for (int j = 0; j <= p.size; ++j) {
          const float* e = p.entry(i, j);
          ASSERT_TRUE(std::isfinite(e[3]) && e[3] >= 0 && e[3] <= 1) << i << " " << j << " r " << r << " a " << e[3];
          for (int k = 0; k < 3; ++k)
            ASSERT_TRUE(std::isfinite(e[k]) && e[k] >= 0 && e[k] <= e[3] * (1 + 1e-6f) + 1e-7f) << i << " " << j << " r " << r;
        }
      if (tf == &zero)
        for (float x : p.rgba) ASSERT_EQ(x, 0.f);
      if (tf == &opaque) {
        // Every segment is opaque, coloured by its front value.
        EXPECT_EQ(p.entry(10, 50)[3], 1.f);
        EXPECT_NEAR(p.entry(10, 50)[0], opaque.eval(10.0 / 64)[0], 1e-6);
        EXPECT_NEAR(p.entry(50, 10)[0], opaque.eval(50.0 / 64)[0], 1e-6);
      }
      if (tf == &spike) EXPECT_EQ(p.entry(0, 64)[3], 1.f);  // crosses the opaque value
    }
  }
}
