// A tiny end-to-end bench run: rows for every configuration, errors against cached references,
// missing datasets skipped with a note; the untuned-TF leg (its rows, references and peers) and
// the interleaved thread-scaling rows. Structure only: no time is asserted.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "bench/bench_runner.h"
#include "bench/orbit.h"
#include "bench/peers.h"
#include "io/volume_io.h"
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
    if (x.config == config && x.shading == shading && x.group != "threads" && !x.untunedTf) return &x;
  return nullptr;
}

std::vector<const Row*> benchUntunedRows(const BenchResults& r) {
  std::vector<const Row*> out;
  for (auto& x : r.rows)
    if (x.untunedTf) out.push_back(&x);
  return out;
}

std::string benchFileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Our reference of efield at orbit view `view` (4 views, elevation 20), 32x32 unshaded, under `tf`.
tcvol::Image efieldReference32(const std::string& tf, int view) {
  const tcvol::Volume vol = tcvol::loadVolume("builtin:efield");
  tcvol::ReferenceRenderer ref(vol);
  tcvol::Settings s;
  s.mode = tcvol::RenderMode::Reference;
  s.width = s.height = 32;
  s.camera = orbitViews(4, 20)[view];
  s.threads = 2;
  tcvol::Image img;
  ref.render(s, tcvol::Camera::make(s.camera, vol.halfExtent(), 32, 32), tcvol::TransferFunction::fromSpec(tf), img);
  return img;
}

}  // namespace

TEST(BenchRunner, TinyRunMeasuresEveryConfiguration) {
  BenchConfig c = tinyConfig("bench-runner");
  BenchResults r = runBench(c);
  const std::size_t perGroup = ladderConfigs().size() + sweepConfigs(allAccelerations(), true).size() + 1 + 2;  // + defaults + threads
  EXPECT_EQ(r.rows.size(), 2 * perGroup + 2);  // efield, unshaded and shaded; + the untuned leg's defaults
  EXPECT_EQ(r.threadRows.size(), 2u);
  EXPECT_EQ(r.refMisses, 8);  // 2 views x 2 shadings, for the preset and again for the untuned TF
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
  EXPECT_EQ(again.refHits, 8);
  EXPECT_EQ(again.refMisses, 0);
  EXPECT_DOUBLE_EQ(find(again, "brute", false)->psnr, find(r, "brute", false)->psnr);
}

TEST(BenchRunner, NothingToRunIsAnError) {
  BenchConfig c = tinyConfig("bench-runner-empty");
  c.sizes.clear();
  EXPECT_THROW(runBench(c), tcvol::Error);
}

// The untuned leg: the defaults again under grey-ramp at every size and shading, with their own
// references (a different TF is a different cache key), labelled in every output; the ladder,
// sweeps and thread rows stay on the preset.
TEST(BenchRunner, UntunedLegAddsDefaultsUnderTheUntunedTf) {
  BenchConfig c = tinyConfig("bench-runner-untuned");
  c.datasets.resize(1);  // efield, preset "efield"
  c.sweeps = false;
  BenchResults r = runBench(c);
  auto u = benchUntunedRows(r);
  ASSERT_EQ(u.size(), 2u);  // unshaded and shaded
  for (const Row* x : u) {
    EXPECT_EQ(x->config, "defaults");
    EXPECT_EQ(x->group, "defaults");
    EXPECT_EQ(x->tf, "grey-ramp");
    EXPECT_EQ(x->threads, c.threads);
    EXPECT_EQ(x->errorViews, 2);
    EXPECT_GT(x->floorMs, 0);
    const Row* preset = find(r, "defaults", x->shading);
    ASSERT_TRUE(preset);
    EXPECT_EQ(preset->tf, "efield");
    EXPECT_NE(x->psnr, preset->psnr);  // measured against its own references, not the preset's
    // Its own Pareto group: a lone point is on its front.
    EXPECT_TRUE(x->front);
  }
  for (auto& x : r.rows)
    if (!x.untunedTf) EXPECT_EQ(x.tf, "efield") << x.config;
  for (auto& t : r.threadRows) EXPECT_EQ(t.tf, "efield");
  EXPECT_EQ(r.refMisses, 8);
  EXPECT_GE(r.untunedSeconds, r.untunedReferenceSeconds);
  EXPECT_GT(r.untunedReferenceSeconds, 0);  // its references were rendered, not found
  EXPECT_LT(r.untunedSeconds, r.wallSeconds);

  writeReports(r);
  const std::string rows = benchFileText(c.outDir + "/rows.csv");
  EXPECT_NE(rows.find(",tf,tf_role\n"), std::string::npos);
  EXPECT_NE(rows.find("\"defaults\""), std::string::npos);
  EXPECT_NE(rows.find(",\"grey-ramp\",untuned\n"), std::string::npos);
  EXPECT_NE(rows.find(",\"efield\",preset\n"), std::string::npos);
  const std::string md = benchFileText(c.outDir + "/bench.md");
  EXPECT_NE(md.find("## efield 32x32 unshaded, TF grey-ramp (untuned)"), std::string::npos);
  EXPECT_NE(md.find("## efield 32x32 shaded, TF efield (preset)"), std::string::npos);
  EXPECT_NE(md.find("## Preset TF against the untuned TF (defaults)"), std::string::npos);
  std::FILE* f = std::tmpfile();
  ASSERT_TRUE(f);
  printSummary(r, f);
  std::rewind(f);
  std::string summary;
  for (int ch; (ch = std::fgetc(f)) != EOF;) summary += static_cast<char>(ch);
  std::fclose(f);
  EXPECT_NE(summary.find("efield 32x32 unshaded, TF grey-ramp (untuned)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("untuned efield 32x32 shaded defaults 2t: efield "), std::string::npos) << summary;
  EXPECT_NE(summary.find("untuned-TF leg (grey-ramp)"), std::string::npos) << summary;
}

// A preset that is the untuned TF gets no second leg, only a note; an empty untuned TF
// (`--untuned-tf none`) none at all.
TEST(BenchRunner, UntunedLegSkippedWhenThePresetIsTheUntunedTf) {
  BenchConfig c = tinyConfig("bench-runner-untuned-dup");
  c.datasets = {{"efield", "builtin:efield", "grey-ramp"}};
  c.sweeps = false;
  c.threadScaling = false;
  c.flat = false;
  BenchResults r = runBench(c);
  EXPECT_TRUE(benchUntunedRows(r).empty());
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("is the untuned TF grey-ramp"), std::string::npos) << r.notes[0];
  EXPECT_EQ(r.refMisses, 2);

  c.datasets = {{"efield", "builtin:efield", "efield"}};
  c.untunedTf.clear();
  BenchResults none = runBench(c);
  EXPECT_TRUE(benchUntunedRows(none).empty());
  EXPECT_TRUE(none.notes.empty());
  EXPECT_EQ(none.untunedSeconds, 0);
}

// Thread scaling interleaved view by view: a 1- and a 2-thread row over the whole orbit, with
// their errors, and the per-view efficiency spread ordered min <= median <= max.
TEST(BenchRunner, ThreadRowsAreInterleavedPairs) {
  BenchConfig c = tinyConfig("bench-runner-threads");
  c.datasets.resize(1);
  c.sweeps = false;
  c.untunedTf.clear();
  c.shaded = false;
  c.repeat = 2;
  BenchResults r = runBench(c);
  std::vector<const Row*> t;
  for (auto& x : r.rows)
    if (x.group == "threads") t.push_back(&x);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0]->threads, 1);
  EXPECT_EQ(t[1]->threads, 2);
  for (const Row* x : t) {
    EXPECT_EQ(x->config, "defaults");
    EXPECT_EQ(x->views, 4);
    EXPECT_EQ(x->errorViews, 2);
    EXPECT_GT(x->medianMs, 0);
    EXPECT_GT(x->floorMs, 0);
  }
  // The same frames at either thread count: the same image, so the same error.
  EXPECT_DOUBLE_EQ(t[0]->psnr, t[1]->psnr);
  EXPECT_DOUBLE_EQ(t[0]->samplesPerPixel, t[1]->samplesPerPixel);
  ASSERT_EQ(r.threadRows.size(), 1u);
  const ThreadRow& tr = r.threadRows[0];
  EXPECT_DOUBLE_EQ(tr.ms1, t[0]->medianMs);
  EXPECT_DOUBLE_EQ(tr.ms2, t[1]->medianMs);
  EXPECT_DOUBLE_EQ(tr.efficiency, tr.ms1 / (2 * tr.ms2));
  EXPECT_GT(tr.viewEffMin, 0);
  EXPECT_LE(tr.viewEffMin, tr.viewEffMedian);
  EXPECT_LE(tr.viewEffMedian, tr.viewEffMax);
  writeReports(r);
  const std::string csv = benchFileText(c.outDir + "/threads.csv");
  EXPECT_EQ(csv.rfind("dataset,width,height,shading,config,median_ms_1_thread,median_ms_2_threads,efficiency,psnr_db_1,psnr_db_2,"
                      "view_efficiency_min,view_efficiency_median,view_efficiency_max,tf\n", 0),
            0u);
}

// With the peers installed, each runs under the untuned TF too: it is given the untuned TF, its
// images are closer to our grey-ramp reference than to our efield one, and its row's error is
// against the grey-ramp references.
TEST(BenchRunner, PeersRunUnderTheUntunedTf) {
  const bool volpack = !findVolpackPeer("").empty(), vtk = !findVtkPython("").empty();
  if (!volpack && !vtk) GTEST_SKIP() << "no peer installed";
  BenchConfig c = tinyConfig("bench-runner-untuned-peers");
  c.datasets.resize(1);
  c.sweeps = false;
  c.threadScaling = false;
  c.shaded = false;
  c.peers = true;
  c.peerVolpackSize = c.peerVtkSize = 32;
  BenchResults r = runBench(c);
  for (const std::string peer : {"volpack", "vtk"}) {
    if (peer == "volpack" ? !volpack : !vtk) continue;
    const PeerRow *preset = nullptr, *untuned = nullptr;
    int untunedCount = 0;
    for (auto& p : r.peerRows) {
      if (p.peer != peer) continue;
      if (p.untunedTf) {
        untuned = &p;
        ++untunedCount;
      } else if (p.oursConfig == "defaults") {
        preset = &p;
      }
    }
    ASSERT_TRUE(preset && untuned) << peer;
    EXPECT_EQ(untunedCount, 1) << peer;  // no "fastest >= X dB" row on the untuned leg
    EXPECT_EQ(untuned->tf, "grey-ramp");
    EXPECT_EQ(preset->tf, "efield");
    EXPECT_EQ(untuned->oursConfig, "defaults");
    EXPECT_EQ(untuned->errorViews, 2);
    const std::string dir = c.cacheDir + "/peers/" + peer + "-efield-tf-grey-ramp-32-flat/";
    const tcvol::Image img = tcvol::readPfm(dir + "view_000.pfm");
    const double vsRamp = tcvol::compareImages(img, efieldReference32("grey-ramp", 0)).psnr;
    const double vsPreset = tcvol::compareImages(img, efieldReference32("efield", 0)).psnr;
    EXPECT_GT(vsRamp, vsPreset + 6) << peer;
    EXPECT_GT(untuned->peerPsnr, vsPreset + 6) << peer;  // its row's error: against the grey-ramp references
    std::printf("%s untuned: view 0 %.1f dB against grey-ramp, %.1f dB against efield; row %.1f dB\n", peer.c_str(), vsRamp,
                vsPreset, untuned->peerPsnr);
    if (peer == "volpack") {
      std::ifstream in(dir + "stats.json");
      ASSERT_TRUE(in) << dir;
      EXPECT_EQ(nlohmann::json::parse(in).at("tf").get<std::string>(), "grey-ramp");
    } else {
      std::ifstream in(dir + "scene.json");
      ASSERT_TRUE(in) << dir;
      EXPECT_EQ(nlohmann::json::parse(in).at("tf"), nlohmann::json::parse("[[0,0,0,0,0],[1,1,1,1,1]]"));
    }
  }
}
