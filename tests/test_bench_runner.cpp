// A tiny end-to-end bench run: rows for every configuration, errors against cached references,
// missing datasets skipped with a note.
#include <filesystem>

#include <gtest/gtest.h>

#include "bench/bench_runner.h"
#include "renderer/error.h"
#include "tests/test_util.h"

using namespace tcvol::bench;

namespace {

BenchConfig tinyConfig(const std::string& name) {
  BenchConfig c = quickConfig();
  c.datasets = {{"efield", "builtin:efield", "efield"}, {"missing", "/nonexistent/volume.nii.gz", "grey-ramp"}};
  c.sizes = {32};
  c.views = 4;
  c.refViews = 2;
  c.threads = 2;
  c.outDir = (tcvol::test::outputDir() / (name + "-out")).string();
  c.cacheDir = (tcvol::test::outputDir() / (name + "-cache")).string();
  std::filesystem::remove_all(c.cacheDir);
  return c;
}

const Row* find(const BenchResults& r, const std::string& config, bool shading) {
  for (auto& x : r.rows)
    if (x.config == config && x.shading == shading && x.group != "threads") return &x;
  return nullptr;
}

}  // namespace

TEST(BenchRunner, TinyRunMeasuresEveryConfiguration) {
  BenchConfig c = tinyConfig("bench-runner");
  BenchResults r = runBench(c);
  const std::size_t perGroup = ladderConfigs().size() + sweepConfigs(allAccelerations(), true).size() + 1 + 2;  // + defaults + threads
  EXPECT_EQ(r.rows.size(), 2 * perGroup);  // efield, unshaded and shaded
  EXPECT_EQ(r.threadRows.size(), 2u);
  EXPECT_EQ(r.refMisses, 4);  // 2 views x 2 shadings
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("skipped missing"), std::string::npos);
  ASSERT_EQ(r.floors.size(), 2u);  // efield unshaded and shaded
  for (auto& f : r.floors) EXPECT_TRUE(f.scalarNs > 0 && f.simdNs > 0) << f.dataset;
  for (auto& x : r.rows) EXPECT_GT(x.floorMs, 0) << x.config;  // every row has its floor
  for (bool shading : {false, true}) {
    const Row* brute = find(r, "brute", shading);
    const Row* ert = find(r, "+ERT", shading);
    const Row* fine = find(r, "step 0.25", shading);
    const Row* all = find(r, ladderConfigs().back().name, shading);  // the sweeps' base
    ASSERT_TRUE(brute && ert && fine && all);
    EXPECT_EQ(brute->errorViews, 2);
    EXPECT_EQ(brute->views, 4);
    EXPECT_GT(brute->psnr, 40);               // step 0.5, no ERT: close to the reference
    EXPECT_GE(brute->psnr, ert->psnr - 1e-9);  // early termination only adds error
    EXPECT_GT(brute->takenPerNeeded, ert->takenPerNeeded);  // boundary cells skip empty space
    EXPECT_GT(fine->samplesPerPixel, all->samplesPerPixel);
    EXPECT_GT(brute->medianMs, 0);
    EXPECT_GE(brute->p90Ms, brute->medianMs);
  }
  // The second run finds every reference in the cache and gives the same errors.
  BenchResults again = runBench(c);
  EXPECT_EQ(again.refHits, 4);
  EXPECT_EQ(again.refMisses, 0);
  EXPECT_DOUBLE_EQ(find(again, "brute", false)->psnr, find(r, "brute", false)->psnr);
}

TEST(BenchRunner, NothingToRunIsAnError) {
  BenchConfig c = tinyConfig("bench-runner-empty");
  c.sizes.clear();
  EXPECT_THROW(runBench(c), tcvol::Error);
}
