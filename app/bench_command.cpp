// tcvol bench: speed against error over an orbit, for the acceleration ladder, threshold
// sweeps, thread scaling and (with --peers) VolPack and VTK, and the defaults and peers again
// under an untuned TF (--untuned-tf). The work is in bench/.
#include <cstdio>
#include <sstream>

#include "app/commands.h"
#include "bench/bench_runner.h"
#include "renderer/transfer_function.h"

namespace tcvol {
namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  struct State {
    bool quick = false, peers = false, noSweeps = false, noThreads = false;
    std::string datasets, sizes, shading = "both", out, cache, volpack, python, untunedTf = bench::kUntunedTf;
    int views = 0, refViews = 0, threads = 0, refThreads = 0, warmup = -1, repeat = 0;
    double elevation = 20;
    CLI::Option* elevationOpt = nullptr;
  };
  auto st = std::make_shared<State>();
  auto* b = app.add_subcommand("bench", "speed against error: ladder, sweeps, thread scaling, peers (bench/results)");
  b->add_flag("--quick", st->quick, "builtins + brainsmall at 256x256, 12 views, 3 references, short sweeps (< 2 min)");
  b->add_option("--datasets", st->datasets, "comma-separated: efield, marschner-lobb, brainsmall, ch2, ch2better or volume specs");
  b->add_option("--sizes", st->sizes, "comma-separated square image sizes (default 256,512)");
  b->add_option("--views", st->views, "orbit views (default 36: every 10 degrees)")->check(CLI::Range(1, 3600));
  b->add_option("--ref-views", st->refViews, "views with a reference image (default 6: every 6th)")->check(CLI::Range(1, 3600));
  st->elevationOpt = b->add_option("--elevation", st->elevation, "orbit elevation in degrees (default 20)");
  b->add_option("--shading", st->shading, "off | on | both (default both)")->check(CLI::IsMember({"off", "on", "both"}));
  b->add_option("--threads", st->threads, "render threads (default 2)")->check(CLI::Range(1, 1024));
  b->add_option("--ref-threads", st->refThreads, "reference renderer threads (default 2)")->check(CLI::Range(1, 1024));
  b->add_option("--warmup", st->warmup, "untimed frames before each configuration (default 1)")->check(CLI::Range(0, 100));
  b->add_option("--repeat", st->repeat, "renders per view, the fastest counts (default 1; 3 on a busy machine)")->check(CLI::Range(1, 100));
  b->add_flag("--no-sweeps", st->noSweeps, "skip the threshold sweeps");
  b->add_flag("--no-thread-scaling", st->noThreads, "skip the 1- and 2-thread runs");
  b->add_option("--untuned-tf", st->untunedTf,
                "TF file or preset of the untuned leg: the defaults and the peers again under it, beside each preset "
                "(default grey-ramp; none: skip)");
  b->add_flag("--peers", st->peers, "also run VolPack (tcvol-peer-volpack, 256x256, 1 thread) and VTK (bench/vtk_peer.py, 512x512, 2 threads)");
  b->add_option("--out", st->out, "results folder (default <source>/bench/results)");
  b->add_option("--cache", st->cache, "reference cache folder (default <build>/bench-cache)");
  b->add_option("--volpack", st->volpack, "path of tcvol-peer-volpack (default: the one built here)");
  b->add_option("--python", st->python, "python3 with VTK for the VTK peer (default: $TCVOL_PYTHON, /usr/bin/python3)");
  return {b, [st] {
            bench::BenchConfig c = st->quick ? bench::quickConfig() : bench::fullConfig();
            if (!st->datasets.empty()) {
              c.datasets.clear();
              for (auto& d : splitList(st->datasets)) c.datasets.push_back(bench::resolveDataset(d));
            }
            for (auto& d : c.datasets)
              if (d.tf.empty()) d.tf = defaultTransferFunction(d.spec);
            if (st->untunedTf == "none") c.untunedTf.clear();
            else {
              try {
                TransferFunction::fromSpec(st->untunedTf);  // refused before anything is rendered
              } catch (const std::exception& e) {
                throw Error(std::string("--untuned-tf: ") + e.what());
              }
              c.untunedTf = st->untunedTf;
            }
            if (!st->sizes.empty()) {
              c.sizes.clear();
              for (auto& s : splitList(st->sizes)) {
                int v = 0;
                try {
                  v = std::stoi(s);
                } catch (const std::exception&) {
                }
                if (v < 1 || v > 8192) throw Error("--sizes takes comma-separated sizes in 1..8192, got '" + s + "'");
                c.sizes.push_back(v);
              }
            }
            if (st->views) c.views = st->views;
            if (st->refViews) c.refViews = std::min(st->refViews, c.views);
            if (st->elevationOpt->count()) c.elevation = st->elevation;
            c.flat = st->shading != "on";
            c.shaded = st->shading != "off";
            if (st->threads) c.threads = st->threads;
            if (st->refThreads) c.refThreads = st->refThreads;
            if (st->warmup >= 0) c.warmup = st->warmup;
            if (st->repeat) c.repeat = st->repeat;
            if (st->noSweeps) c.sweeps = false;
            if (st->noThreads) c.threadScaling = false;
            c.peers = st->peers;
            if (!st->out.empty()) c.outDir = st->out;
            if (!st->cache.empty()) c.cacheDir = st->cache;
            c.volpackPeer = st->volpack;
            c.python = st->python;
            bench::BenchResults r = bench::runBench(c);
            bench::writeReports(r);
            bench::printSummary(r, stdout);
            return 0;
          }};
}

}  // namespace tcvol
