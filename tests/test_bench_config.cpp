// The bench's configurations: each ladder row adds one acceleration; each sweep row varies one field.
#include <gtest/gtest.h>

#include "bench/bench_config.h"

using namespace tcvol;
using namespace tcvol::bench;

namespace {

// The fields a configuration may set (size, camera, shading, threads are set per run).
int differences(const Settings& a, const Settings& b) {
  return (a.mode != b.mode) + (a.step != b.step) + (a.ert != b.ert) + (a.optimalInterpolation != b.optimalInterpolation) +
         ((a.adaptiveDepth != b.adaptiveDepth) || (a.densityThreshold != b.densityThreshold)) +
         ((a.imageRegion != b.imageRegion) || (a.colorThreshold != b.colorThreshold)) + (a.emptySkip != b.emptySkip) +
         (a.simd != b.simd) + (a.preintegrate != b.preintegrate);
}

}  // namespace

TEST(BenchConfig, LadderAddsOneAccelerationPerRow) {
  auto l = ladderConfigs();
  ASSERT_GE(l.size(), 7u);
  EXPECT_EQ(l.front().name, "brute");
  EXPECT_EQ(l.front().settings.mode, RenderMode::Brute);
  EXPECT_EQ(l.front().settings.ert, 1.0);
  EXPECT_EQ(l[1].name, "+boundary cells");
  EXPECT_EQ(l[1].settings.mode, RenderMode::Fast);
  EXPECT_EQ(l[2].name, "+ERT");
  EXPECT_EQ(l[2].settings.ert, Settings{}.ert);
  for (std::size_t i = 1; i < l.size(); ++i) {
    EXPECT_EQ(differences(l[i - 1].settings, l[i].settings), 1) << l[i].name;
    EXPECT_EQ(l[i].group, "ladder");
  }
  const Settings all = allAccelerations();
  EXPECT_TRUE(all.optimalInterpolation && all.adaptiveDepth && all.simd && all.emptySkip);
  EXPECT_EQ(all.imageRegion, kImageRegion);
  EXPECT_EQ(all.densityThreshold, Settings{}.densityThreshold);
  EXPECT_EQ(all.colorThreshold, Settings{}.colorThreshold);
  EXPECT_EQ(all.effectiveStep(), Settings{}.effectiveStep());
  EXPECT_EQ(defaultConfig().settings.imageRegion, Settings{}.imageRegion);
}

TEST(BenchConfig, SweepsVaryOneParameterFromTheBase) {
  const Settings base = allAccelerations();
  for (bool quick : {false, true}) {
    auto s = sweepConfigs(base, quick);
    ASSERT_FALSE(s.empty());
    for (auto& c : s) {
      EXPECT_EQ(c.group, "sweep");
      EXPECT_EQ(differences(base, c.settings), 1) << c.name;
      EXPECT_FALSE(c.param.empty());
    }
  }
  EXPECT_LT(sweepConfigs(base, true).size(), sweepConfigs(base, false).size());
}

TEST(BenchConfig, DatasetsByNameOrSpec) {
  EXPECT_EQ(resolveDataset("ch2").spec, "/usr/share/mricron/templates/ch2.nii.gz");
  EXPECT_EQ(resolveDataset("efield").spec, "builtin:efield");
  EXPECT_EQ(resolveDataset("builtin:spheres").name, "spheres");
  EXPECT_EQ(resolveDataset("/data/head.nii.gz").name, "head");
  EXPECT_EQ(resolveDataset("/data/head.nii.gz").spec, "/data/head.nii.gz");
  EXPECT_EQ(quickConfig().sizes, std::vector<int>{256});
  EXPECT_EQ(fullConfig().views, 36);
  EXPECT_EQ(fullConfig().refViews, 6);
}

TEST(BenchConfig, CombinedConfigsAreFasterSettingsThanTheDefaults) {
  const auto c = combinedConfigs();
  ASSERT_FALSE(c.empty());
  for (auto& x : c) {
    EXPECT_EQ(x.group, "combined");
    EXPECT_GE(x.settings.effectiveStep(), Settings{}.effectiveStep()) << x.name;
    EXPECT_GE(differences(allAccelerations(), x.settings), 2) << x.name;
  }
}
