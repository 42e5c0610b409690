// Transfer functions, opacity correction and the emptiness test.
#include <cmath>
#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "renderer/error.h"
#include "renderer/transfer_function.h"

using namespace tcvol;

TEST(TransferFunction, InterpolatesAndClamps) {
  TransferFunction tf({{0.2, 0, 0, 0, 0}, {0.6, 1, 0.5, 0, 0.8}});
  auto a = tf.eval(0.4);
  EXPECT_DOUBLE_EQ(a[0], 0.5);
  EXPECT_DOUBLE_EQ(a[1], 0.25);
  EXPECT_DOUBLE_EQ(a[3], 0.4);
  EXPECT_EQ(tf.eval(0.0)[3], 0);
  EXPECT_DOUBLE_EQ(tf.eval(1.0)[3], 0.8);
}

TEST(TransferFunction, StepAtRepeatedValue) {
  TransferFunction tf({{0, 0, 0, 0, 0}, {0.5, 0, 0, 0, 0}, {0.5, 1, 1, 1, 1}, {1, 1, 1, 1, 1}});
  EXPECT_EQ(tf.eval(0.49)[3], 0);
  EXPECT_EQ(tf.eval(0.5)[3], 1);
}

TEST(TransferFunction, ParsesTheTextFormat) {
  std::istringstream in("# comment\n0 0 0 0 0\n\n 0.5 1 0 0 0.5 # red\n1 1 1 1 1\n");
  TransferFunction tf = TransferFunction::parse(in, "test");
  ASSERT_EQ(tf.points().size(), 3u);
  EXPECT_DOUBLE_EQ(tf.points()[1].a, 0.5);
}

TEST(TransferFunction, RejectsBadText) {
  for (const char* bad : {"", "0 0 0 0\n", "0 0 0 0 0 0\n", "0.5 0 0 0 0\n0.2 0 0 0 0\n", "0 0 0 0 2\n", "x y z\n",
                          "nan 0 0 0 0\n"}) {
    std::istringstream in(bad);
    EXPECT_THROW(TransferFunction::parse(in, "bad"), Error) << bad;
  }
}

TEST(TransferFunction, PresetsLoad) {
  auto names = TransferFunction::presetNames();
  for (const char* want : {"grey-ramp", "ct-bone", "efield", "spheres", "marschner-lobb"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  for (auto& n : names) EXPECT_NO_THROW(TransferFunction::fromSpec(n)) << n;
  EXPECT_THROW(TransferFunction::fromSpec("no-such-preset"), Error);
}

TEST(OpacityCorrection, MatchesThePowerLawAndKeepsTinyOpacities) {
  EXPECT_NEAR(correctOpacity(0.3, 0.5), 1 - std::pow(0.7, 0.5), 1e-15);
  EXPECT_NEAR(correctOpacity(0.3, 2.0), 1 - 0.49, 1e-15);
  EXPECT_EQ(correctOpacity(0, 0.25), 0);
  EXPECT_EQ(correctOpacity(1, 0.25), 1);
  // 1 - (1 - 1e-12)^0.5 would lose most digits; expm1/log1p keeps them.
  EXPECT_NEAR(correctOpacity(1e-12, 0.5) / 5e-13, 1, 1e-6);
  // Two half steps compose to one full step.
  double h = correctOpacity(0.6, 0.5);
  EXPECT_NEAR(1 - (1 - h) * (1 - h), 0.6, 1e-14);
}

TEST(OpacityBins, EmptyExactlyWhereTheTableIsZero) {
  TransferFunction tf({{0, 0, 0, 0, 0}, {0.5, 0, 0, 0, 0}, {0.75, 1, 1, 1, 1}, {1, 1, 1, 1, 1}});
  OpacityBins bins;
  bins.build(tf);
  auto empty = [&](float lo, float hi) { return !bins.anyOpaque(OpacityBins::entryLo(lo), OpacityBins::entryHi(hi)); };
  EXPECT_TRUE(empty(0, 0));
  EXPECT_TRUE(empty(0.1f, 0.49f));
  EXPECT_TRUE(empty(0.2f, 0.4999f));  // alpha is 0 up to 0.5
  EXPECT_FALSE(empty(0.2f, 0.501f));
  EXPECT_FALSE(empty(0.9f, 0.9f));
  // Every value the table gives opacity to is inside a non-empty range.
  TfTable table;
  table.build(tf, 1.0);
  for (int e = 0; e < TfTable::kBins; ++e) {
    float v = (e + 0.5f) / TfTable::kBins;
    float a = table.rgba[e * 4 + 3] + 0.5f * (table.rgba[e * 4 + 7] - table.rgba[e * 4 + 3]);
    if (a > 0) {
      EXPECT_FALSE(empty(v, v)) << v;
    }
  }
}
