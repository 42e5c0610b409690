// ParallelGuard (renderer/parallel_guard.h): an exception inside an OpenMP region reaches
// the calling thread, and through the CLI, a failed allocation in any parallel region is the
// one-line "out of memory" and exit 1, never std::terminate.
#include "renderer/parallel_guard.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "bench/needed_samples.h"
#include "io/builtin_datasets.h"
#include "renderer/camera.h"
#include "renderer/grid.h"
#include "renderer/transfer_function.h"
#include "tests/test_util.h"

namespace tcvol {
namespace {

TEST(ParallelGuard, TheFirstExceptionReachesTheCallerAndTheRestIsSkipped) {
  ParallelGuard guard("test.region");
  std::atomic<int> ran{0};
#pragma omp parallel for num_threads(4) schedule(static, 1)
  for (int i = 0; i < 1000; ++i)
    guard.run([&] {
      ++ran;
      if (i == 0) throw std::runtime_error("iteration 0");
    });
  EXPECT_TRUE(guard.failed());
  EXPECT_LT(ran.load(), 1000);  // iterations after the failure do no work
  try {
    guard.rethrow();
    ADD_FAILURE() << "nothing was rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "iteration 0");
  }
}

TEST(ParallelGuard, NoExceptionNoRethrow) {
  ParallelGuard guard("test.region");
  std::atomic<int> ran{0};
#pragma omp parallel for num_threads(4)
  for (int i = 0; i < 100; ++i) guard.run([&] { ++ran; });
  EXPECT_FALSE(guard.failed());
  EXPECT_NO_THROW(guard.rethrow());
  EXPECT_EQ(ran.load(), 100);
}

TEST(ParallelGuard, InjectionNamesOneRegion) {
  ::setenv("TCVOL_INJECT_BAD_ALLOC", "test.other", 1);
  {
    ParallelGuard guard("test.region");
#pragma omp parallel for num_threads(2)
    for (int i = 0; i < 10; ++i) guard.run([] {});
    EXPECT_NO_THROW(guard.rethrow());
  }
  ::setenv("TCVOL_INJECT_BAD_ALLOC", "test.region", 1);
  {
    ParallelGuard guard("test.region");
#pragma omp parallel for num_threads(2)
    for (int i = 0; i < 10; ++i) guard.run([] {});
    EXPECT_THROW(guard.rethrow(), std::bad_alloc);
  }
  ::unsetenv("TCVOL_INJECT_BAD_ALLOC");
}

// The bench's region has no CLI run small enough for a test: called directly.
TEST(ParallelGuard, TheBenchRegionRethrows) {
  Grid g = normalisedGrid(makeBuiltin("efield"));
  const TransferFunction tf = TransferFunction::fromSpec("efield");
  const Camera cam = Camera::make({30, 20, 0, 1, 0, 0}, g.halfExtent(), 16, 16);
  EXPECT_NO_THROW(bench::countNeededSamples(g, tf, cam, 0.5, 0.98, 2));
  ::setenv("TCVOL_INJECT_BAD_ALLOC", "bench.needed", 1);
  EXPECT_THROW(bench::countNeededSamples(g, tf, cam, 0.5, 0.98, 2), std::bad_alloc);
  ::unsetenv("TCVOL_INJECT_BAD_ALLOC");
}

// Every parallel region of the renderer, the LOD build and the built-in volumes, made to
// fail as an allocation inside it would: the command says "out of memory" in one line and
// exits 1 (an exception escaping the region was a SIGABRT). Each command first runs clean
// without the failure; with it, a region the command does not reach would exit 0.
TEST(ParallelGuard, EveryRegionsFailureIsOneLineAndExitOne) {
  const std::string out = "--pfm '" + std::string(TCVOL_TEST_OUTPUT_DIR) + "/parallel-guard.pfm'";
  const std::string efield = "render -v builtin:efield --size 48x48 --threads 2 " + out;
  const std::string raw = std::string(TCVOL_TEST_OUTPUT_DIR) + "/parallel-guard.raw";
  {
    std::FILE* f = std::fopen(raw.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    for (int i = 0; i < 16 * 16 * 16; ++i) std::fputc(i * 7 % 251, f);
    std::fclose(f);
  }
  const struct {
    const char* region;
    std::string args;
  } cases[] = {
      {"traversal.balanced", efield + " --schedule balanced"},
      {"traversal.rows", efield + " --schedule dynamic"},
      {"traversal.stealing", efield + " --schedule stealing"},
      {"projection", efield},
      {"projection.merge", efield},
      {"grid.bricks", efield},
      {"grid.quantise", "render -v builtin:marschner-lobb --size 48x48 --threads 2 " + out},
      {"boundary.bricks", efield},
      {"boundary.cells", efield},
      {"empty.dilate", efield},
      {"reference.copy", efield + " --mode reference"},
      {"reference.render", efield + " --mode reference"},
      {"lod.filter", efield + " --level 1"},
      {"lod.upsample", efield + " --budget 1000"},  // the controller's calibration samples coarser images
      {"io.read", "render -v '" + raw + "' --dims 16x16x16 --type u8 --size 48x48 --threads 2 " + out},
      {"builtin.phantom", "render -v builtin:phantom:32 --size 48x48 --threads 2 " + out},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.region);
    const test::CliRun ok = test::runTcvol(c.args);
    ASSERT_EQ(ok.rc, 0) << ok.out;
    const test::CliRun r = test::runTcvol(c.args, std::string("TCVOL_INJECT_BAD_ALLOC=") + c.region);
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_EQ(r.out, "tcvol: error: out of memory\n");
  }
}

}  // namespace
}  // namespace tcvol
