#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "bench/orbit.h"
#include "bench/pareto.h"
#include "renderer/atomic_file.h"
#include "renderer/error.h"
#include "renderer/settings.h"

namespace tcvol::bench {
namespace fs = std::filesystem;

double tablePsnr(double psnr) { return std::isfinite(psnr) ? psnr : 999.0; }

namespace {

// A group is one (dataset, size, shading, TF): rows under different TFs are different images,
// so they never share a Pareto front.
using GroupKey = std::tuple<std::string, int, int, bool, std::string, bool>;
GroupKey groupOf(const Row& r) { return {r.dataset, r.width, r.height, r.shading, r.tf, r.untunedTf}; }
GroupKey groupOf(const PeerRow& q) { return {q.dataset, q.width, q.height, q.shading, q.tf, q.untunedTf}; }

std::string f(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}
std::string db(double psnr) { return std::isfinite(psnr) ? f("%.2f", psnr) : "identical"; }
std::string shadingName(bool s) { return s ? "shaded" : "unshaded"; }
std::string sizeName(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }
std::string tfName(const std::string& tf, bool untuned) { return "TF " + tf + (untuned ? " (untuned)" : " (preset)"); }
std::string tfName(const GroupKey& g) { return tfName(std::get<4>(g), std::get<5>(g)); }
std::string groupTitle(const GroupKey& g) {
  return std::get<0>(g) + " " + sizeName(std::get<1>(g), std::get<2>(g)) + " " + shadingName(std::get<3>(g)) + ", " + tfName(g);
}

// The preset's row of the same dataset, size, shading, configuration and threads as an
// untuned-TF row; nullptr when none.
const Row* presetTwin(const std::vector<Row>& rows, const Row& u) {
  for (auto& x : rows)
    if (!x.untunedTf && x.dataset == u.dataset && x.width == u.width && x.height == u.height && x.shading == u.shading &&
        x.config == u.config && x.group == u.group && x.threads == u.threads)
      return &x;
  return nullptr;
}
const PeerRow* presetTwin(const std::vector<PeerRow>& rows, const PeerRow& u) {
  for (auto& x : rows)
    if (!x.untunedTf && x.peer == u.peer && x.dataset == u.dataset && x.width == u.width && x.height == u.height &&
        x.shading == u.shading && x.oursConfig == u.oursConfig)
      return &x;
  return nullptr;
}

void writeAtomically(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  writeFileAtomically(path, text);
}

// Groups in first-appearance order.
std::vector<GroupKey> groupsOf(const std::vector<Row>& rows) {
  std::vector<GroupKey> g;
  for (auto& r : rows)
    if (std::find(g.begin(), g.end(), groupOf(r)) == g.end()) g.push_back(groupOf(r));
  return g;
}

std::string viewList(const BenchConfig& c) {
  std::string s;
  for (int i : referenceViewIndices(c.views, c.refViews)) {
    if (!s.empty()) s += ", ";
    s += f("%g", 360.0 * i / c.views);
  }
  return s;
}

}  // namespace

void markParetoFronts(std::vector<Row>& rows) {
  for (auto& g : groupsOf(rows)) {
    std::vector<std::size_t> idx;
    std::vector<ParetoPoint> pts;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (groupOf(rows[i]) == g) {
        idx.push_back(i);
        pts.push_back({rows[i].medianMs, rows[i].psnr, rows[i].config, rows[i].group});
      }
    for (std::size_t i : idx) rows[i].front = false;
    for (std::size_t k : paretoFront(pts)) rows[idx[k]].front = true;
  }
}

void writeRowsCsv(const BenchResults& r, const std::string& path) {
  std::ostringstream o;
  o << "dataset,width,height,shading,group,config,param,value,threads,views,error_views,median_ms,p90_ms,mean_ms,"
       "psnr_db,rmse,max_abs,worst_view_psnr_db,samples_per_pixel,taken_per_needed,pareto_front,floor_ms,floor_multiple,tf,tf_role\n";
  for (auto& x : r.rows)
    o << x.dataset << ',' << x.width << ',' << x.height << ',' << (x.shading ? 1 : 0) << ',' << x.group << ",\"" << x.config
      << "\",\"" << x.param << "\"," << x.value << ',' << x.threads << ',' << x.views << ',' << x.errorViews << ','
      << f("%.4f", x.medianMs) << ',' << f("%.4f", x.p90Ms) << ',' << f("%.4f", x.meanMs) << ',' << f("%.3f", tablePsnr(x.psnr))
      << ',' << f("%.6g", x.rmse) << ',' << f("%.6g", x.maxAbs) << ',' << f("%.3f", tablePsnr(x.worstPsnr)) << ','
      << f("%.4f", x.samplesPerPixel) << ',' << f("%.4f", x.takenPerNeeded) << ',' << (x.front ? 1 : 0) << ','
      << f("%.4f", x.floorMs) << ',' << f("%.2f", x.floorMultiple) << ",\"" << x.tf << "\"," << (x.untunedTf ? "untuned" : "preset")
      << '\n';
  writeAtomically(path, o.str());
}

void writeThreadsCsv(const BenchResults& r, const std::string& path) {
  std::ostringstream o;
  o << "dataset,width,height,shading,config,median_ms_1_thread,median_ms_2_threads,efficiency,psnr_db_1,psnr_db_2,"
       "view_efficiency_min,view_efficiency_median,view_efficiency_max,tf\n";
  for (auto& t : r.threadRows)
    o << t.dataset << ',' << t.width << ',' << t.height << ',' << (t.shading ? 1 : 0) << ",\"" << t.config << "\","
      << f("%.4f", t.ms1) << ',' << f("%.4f", t.ms2) << ',' << f("%.4f", t.efficiency) << ',' << f("%.3f", tablePsnr(t.psnr1))
      << ',' << f("%.3f", tablePsnr(t.psnr2)) << ',' << f("%.4f", t.viewEffMin) << ',' << f("%.4f", t.viewEffMedian) << ','
      << f("%.4f", t.viewEffMax) << ",\"" << t.tf << "\"\n";
  writeAtomically(path, o.str());
}

void writePeersCsv(const BenchResults& r, const std::string& path) {
  std::ostringstream o;
  o << "peer,dataset,width,height,shading,threads,image_bits,peer_median_ms,peer_p90_ms,peer_preprocess_ms,peer_psnr_db,"
       "peer_rmse,peer_max_abs,error_views,ours_config,ours_median_ms,ours_psnr_db,time_ratio_ours_over_peer,tf,tf_role\n";
  for (auto& p : r.peerRows)
    o << p.peer << ',' << p.dataset << ',' << p.width << ',' << p.height << ',' << (p.shading ? 1 : 0) << ',' << p.threads << ','
      << p.imageBits << ',' << f("%.4f", p.peerMedianMs) << ',' << f("%.4f", p.peerP90Ms) << ',' << f("%.3f", p.peerPreprocessMs)
      << ',' << f("%.3f", tablePsnr(p.peerPsnr)) << ',' << f("%.6g", p.peerRmse) << ',' << f("%.6g", p.peerMaxAbs) << ','
      << p.errorViews << ",\"" << p.oursConfig << "\"," << f("%.4f", p.oursMedianMs) << ',' << f("%.3f", tablePsnr(p.oursPsnr))
      << ',' << f("%.4f", p.timeRatio) << ",\"" << p.tf << "\"," << (p.untunedTf ? "untuned" : "preset") << '\n';
  writeAtomically(path, o.str());
}

void writeMarkdown(const BenchResults& r, const std::string& path) {
  const BenchConfig& c = r.config;
  std::ostringstream o;
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M", std::localtime(&now));
  o << "# tcvol bench: speed against error\n\n";
  o << "Run " << date << (c.quick ? " (`--quick`)" : "") << " on " << r.machine << ", " << c.threads
    << " render threads, wall time " << f("%.0f", r.wallSeconds) << " s. Method: docs/benchmark.md.\n\n";
  if (!r.environment.empty()) o << "Environment: " << r.environment << ".\n\n";
  o << "- Orbit: " << c.views << " views, azimuth 0 to " << f("%g", 360.0 * (c.views - 1) / c.views) << " step "
    << f("%g", 360.0 / c.views) << " deg, elevation " << f("%g", c.elevation) << " deg; " << c.warmup
    << " untimed warm-up frame(s) per configuration; ms = wall time of FastRenderer::render"
    << (c.repeat > 1 ? " (fastest of " + std::to_string(c.repeat) + " renders per view)" : std::string())
    << ", median and p90 over the orbit.\n";
  o << "- **Errors (PSNR, RMSE, max) are computed on the " << referenceViewIndices(c.views, c.refViews).size()
    << " reference views only** (azimuth " << viewList(c)
    << "), against ReferenceRenderer (step L0/16, double, no ERT); PSNR pools the MSE of those views, 'worst' is the worst "
       "single view.\n";
  o << "- samples/px: samples taken / (W H), mean over the orbit. taken/needed: samples taken / samples needed on the "
       "reference views (needed = non-empty samples on the plain lattice at the default step "
    << f("%g", Settings{}.effectiveStep()) << " L0, up to opacity " << f("%g", Settings{}.ert) << "; bench/needed_samples.h).\n";
  o << "- Reference images: " << r.refHits << " from the cache, " << r.refMisses << " rendered (" << c.cacheDir << ").\n";
  o << "- Each ladder row adds one acceleration to the row above it; sweeps vary one parameter of the all-on row.\n";
  if (c.untunedTf.empty())
    o << "- No untuned-TF leg (`--untuned-tf none`): every row uses the dataset's preset TF.\n\n";
  else
    o << "- Untuned-TF leg: the defaults (and, with --peers, the peers) again under TF " << tfLabel(c.untunedTf)
      << " beside each dataset's preset (sections marked \"(untuned)\"); it took " << f("%.0f", r.untunedSeconds) << " s of the "
      << f("%.0f", r.wallSeconds) << " s, " << f("%.0f", r.untunedReferenceSeconds) << " s of it reference renders.\n\n";

  for (auto& g : groupsOf(r.rows)) {
    o << "## " << groupTitle(g) << "\n\n";
    o << "| configuration | threads | median ms | p90 ms | PSNR dB | RMSE | max err | worst view dB | samples/px | taken/needed | front | floor ms | × floor |\n";
    o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (auto& x : r.rows) {
      if (groupOf(x) != g) continue;
      o << "| " << x.config << " | " << x.threads << " | " << f("%.2f", x.medianMs) << " | " << f("%.2f", x.p90Ms) << " | "
        << db(x.psnr) << " | " << f("%.2e", x.rmse) << " | " << f("%.3f", x.maxAbs) << " | " << db(x.worstPsnr) << " | "
        << f("%.2f", x.samplesPerPixel) << " | " << f("%.2f", x.takenPerNeeded) << " | " << (x.front ? "*" : "") << " | " << f("%.2f", x.floorMs) << " | "
        << f("%.1f", x.floorMultiple) << " |\n";
    }
    o << "\n";
  }
  if (!r.threadRows.empty()) {
    o << "## Thread scaling (" << (r.threadRows.front().config) << ", preset TF)\n\n1 and 2 threads interleaved on every view, "
      << "each view's time at each count the fastest of " << std::max(1, c.repeat)
      << " render(s); ms = the median over the orbit of those; efficiency = t1 / (2 t2) of the medians; per view: the "
         "spread of each view's t1 / (2 t2).\n\n";
    o << "| dataset | size | shading | TF | 1 thread ms | 2 threads ms | efficiency | per view min / median / max | PSNR dB (1 / 2) |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    for (auto& t : r.threadRows)
      o << "| " << t.dataset << " | " << sizeName(t.width, t.height) << " | " << shadingName(t.shading) << " | " << t.tf << " | "
        << f("%.2f", t.ms1) << " | " << f("%.2f", t.ms2) << " | " << f("%.2f", t.efficiency) << " | " << f("%.2f", t.viewEffMin)
        << " / " << f("%.2f", t.viewEffMedian) << " / " << f("%.2f", t.viewEffMax) << " | " << db(t.psnr1) << " / " << db(t.psnr2)
        << " |\n";
    o << "\n";
  }
  if (!r.peerRows.empty()) {
    o << "## Peers\n\nSame orbit, same reference views; peer images are " << "8-bit" << " (see bench/README.md for every "
      << "mismatch). ratio = our median ms / the peer's (< 1: we are faster). Peer times exclude its classification / "
         "preprocessing, reported apart.\n\n";
    o << "| peer | dataset | size | shading | TF | threads | peer ms (p90) | peer preprocess ms | peer PSNR dB | peer max err | ours | ours ms | ours PSNR dB | ratio |\n";
    o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (auto& p : r.peerRows)
      o << "| " << p.peer << " | " << p.dataset << " | " << sizeName(p.width, p.height) << " | " << shadingName(p.shading) << " | "
        << tfName(p.tf, p.untunedTf) << " | "
        << p.threads << " | " << f("%.2f", p.peerMedianMs) << " (" << f("%.2f", p.peerP90Ms) << ") | "
        << f("%.1f", p.peerPreprocessMs) << " | " << db(p.peerPsnr) << " | " << f("%.3f", p.peerMaxAbs) << " | " << p.oursConfig
        << " | " << f("%.2f", p.oursMedianMs) << " | " << db(p.oursPsnr) << " | " << f("%.2f", p.timeRatio) << " |\n";
    o << "\n";
  }
  if (std::any_of(r.rows.begin(), r.rows.end(), [](const Row& x) { return x.untunedTf; })) {
    o << "## Preset TF against the untuned TF (defaults)\n\n";
    o << "| dataset | size | shading | threads | preset TF | ms | PSNR dB | untuned TF | ms | PSNR dB |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
    for (auto& u : r.rows) {
      if (!u.untunedTf) continue;
      const Row* p = presetTwin(r.rows, u);
      o << "| " << u.dataset << " | " << sizeName(u.width, u.height) << " | " << shadingName(u.shading) << " | " << u.threads
        << " | " << (p ? p->tf : "-") << " | " << (p ? f("%.2f", p->medianMs) : "-") << " | " << (p ? db(p->psnr) : "-") << " | "
        << u.tf << " | " << f("%.2f", u.medianMs) << " | " << db(u.psnr) << " |\n";
    }
    o << "\n";
    bool peerHeader = false;
    for (auto& u : r.peerRows) {
      if (!u.untunedTf) continue;
      if (!peerHeader)
        o << "| peer | dataset | size | shading | threads | ratio, preset TF | ratio, untuned TF | peer PSNR dB (preset / untuned) | ours PSNR dB (preset / untuned) |\n"
             "|---|---|---|---|---|---|---|---|---|\n";
      peerHeader = true;
      const PeerRow* p = presetTwin(r.peerRows, u);
      o << "| " << u.peer << " | " << u.dataset << " | " << sizeName(u.width, u.height) << " | " << shadingName(u.shading) << " | "
        << u.threads << " | " << (p ? f("%.2f", p->timeRatio) : "-") << " | " << f("%.2f", u.timeRatio) << " | "
        << (p ? db(p->peerPsnr) : "-") << " / " << db(u.peerPsnr) << " | " << (p ? db(p->oursPsnr) : "-") << " / " << db(u.oursPsnr)
        << " |\n";
    }
    if (peerHeader) o << "\n";
  }
  if (!r.floors.empty()) {
    o << "## Floor\n\nThe least a needed sample costs on this CPU (bench/sample_floor.h): interpolate, classify, shade "
         "(shaded rows), composite, with nothing else; a row's floor is its reference views' mean samples needed times the "
         "SIMD cost / threads + its projection time.\n\n";
    o << "| dataset | shading | scalar ns a sample | SIMD ns a sample (8 rays) |\n|---|---|---|---|\n";
    for (auto& x : r.floors)
      o << "| " << x.dataset << " | " << shadingName(x.shading) << " | " << f("%.2f", x.scalarNs) << " | " << f("%.2f", x.simdNs)
        << " |\n";
    o << "\n";
  }
  if (!r.notes.empty()) {
    o << "## Notes\n\n";
    for (auto& n : r.notes) o << "- " << n << "\n";
    o << "\n";
  }
  writeAtomically(path, o.str());
}

void writeParetoSvg(const BenchResults& r, const std::string& path) {
  std::vector<ParetoPanel> panels;
  for (auto& g : groupsOf(r.rows)) {
    ParetoPanel p;
    p.title = groupTitle(g);
    for (auto& x : r.rows)
      if (groupOf(x) == g) {
        std::string label = x.config;
        if (x.group == "threads") label += " (" + std::to_string(x.threads) + "t)";
        p.points.push_back({x.medianMs, x.psnr, label, x.group});
      }
    for (auto& q : r.peerRows)
      if (groupOf(q) == g)
        p.points.push_back({q.peerMedianMs, q.peerPsnr, q.peer + " (" + std::to_string(q.threads) + "t)", "peer"});
    panels.push_back(std::move(p));
  }
  // Peers at a size the rows do not cover (VTK at 512^2 in --quick) get panels of their own,
  // beside our default settings at the same size and thread count.
  const std::size_t rowPanels = panels.size();
  for (auto& q : r.peerRows) {
    const std::string title = groupTitle(groupOf(q));
    auto same = [&](const ParetoPanel& p) { return p.title == title; };
    if (std::any_of(panels.begin(), panels.begin() + rowPanels, same)) continue;  // drawn with its rows
    auto it = std::find_if(panels.begin() + rowPanels, panels.end(), same);
    if (it == panels.end()) it = panels.insert(panels.end(), ParetoPanel{title, {}});
    it->points.push_back({q.oursMedianMs, q.oursPsnr, q.oursConfig + " (" + std::to_string(q.threads) + "t)", "threads"});
    it->points.push_back({q.peerMedianMs, q.peerPsnr, q.peer + " (" + std::to_string(q.threads) + "t)", "peer"});
  }
  writeAtomically(path, paretoSvg(panels, "tcvol bench: median frame ms against PSNR (errors on the reference views)"));
}

void writeReports(const BenchResults& r) {
  const fs::path dir(r.config.outDir);
  fs::create_directories(dir);
  writeRowsCsv(r, (dir / "rows.csv").string());
  writeThreadsCsv(r, (dir / "threads.csv").string());
  writePeersCsv(r, (dir / "peers.csv").string());
  writeMarkdown(r, (dir / "bench.md").string());
  writeParetoSvg(r, (dir / "pareto.svg").string());
}

void printSummary(const BenchResults& r, std::FILE* out) {
  std::fprintf(out, "\n== tcvol bench summary (errors on %zu reference views of %d) ==\n",
               referenceViewIndices(r.config.views, r.config.refViews).size(), r.config.views);
  for (auto& g : groupsOf(r.rows)) {
    std::fprintf(out, "%s\n", groupTitle(g).c_str());
    for (auto& x : r.rows)
      if (groupOf(x) == g && (x.group == "ladder" || x.front || x.untunedTf)) {
        std::string name = x.config;
        if (x.group == "threads") name += " (" + std::to_string(x.threads) + " threads)";
        std::fprintf(out, "  %-28s %8.2f ms (p90 %7.2f)  PSNR %9s dB  max %.3f  taken/needed %6.2f %s\n", name.c_str(), x.medianMs,
                     x.p90Ms, db(x.psnr).c_str(), x.maxAbs, x.takenPerNeeded, x.front ? "front" : "");
      }
  }
  for (auto& t : r.threadRows)
    std::fprintf(out, "threads %s %s %s (interleaved per view): 1t %.2f ms, 2t %.2f ms, efficiency %.2f (per view %.2f..%.2f, median %.2f)\n",
                 t.dataset.c_str(), sizeName(t.width, t.height).c_str(), shadingName(t.shading).c_str(), t.ms1, t.ms2, t.efficiency,
                 t.viewEffMin, t.viewEffMax, t.viewEffMedian);
  for (auto& p : r.peerRows)
    std::fprintf(out, "peer %s %s %s %s %s: %.2f ms (%s dB) vs ours %s %.2f ms (%s dB), ratio %.2f\n", p.peer.c_str(),
                 p.dataset.c_str(), sizeName(p.width, p.height).c_str(), shadingName(p.shading).c_str(),
                 tfName(p.tf, p.untunedTf).c_str(), p.peerMedianMs, db(p.peerPsnr).c_str(), p.oursConfig.c_str(), p.oursMedianMs,
                 db(p.oursPsnr).c_str(), p.timeRatio);
  for (auto& u : r.rows)
    if (u.untunedTf)
      if (const Row* p = presetTwin(r.rows, u))
        std::fprintf(out, "untuned %s %s %s %s %dt: %s %.2f ms (%s dB) | %s %.2f ms (%s dB)\n", u.dataset.c_str(),
                     sizeName(u.width, u.height).c_str(), shadingName(u.shading).c_str(), u.config.c_str(), u.threads, p->tf.c_str(),
                     p->medianMs, db(p->psnr).c_str(), u.tf.c_str(), u.medianMs, db(u.psnr).c_str());
  for (auto& u : r.peerRows)
    if (u.untunedTf)
      if (const PeerRow* p = presetTwin(r.peerRows, u))
        std::fprintf(out, "untuned peer %s %s %s %s: ratio ours / peer %.2f with %s, %.2f with %s\n", u.peer.c_str(), u.dataset.c_str(),
                     sizeName(u.width, u.height).c_str(), shadingName(u.shading).c_str(), p->timeRatio, p->tf.c_str(), u.timeRatio,
                     u.tf.c_str());
  if (!r.config.untunedTf.empty())
    std::fprintf(out, "untuned-TF leg (%s): %.0f s of the run, %.0f s of it reference renders\n", tfLabel(r.config.untunedTf).c_str(),
                 r.untunedSeconds, r.untunedReferenceSeconds);
  for (auto& n : r.notes) std::fprintf(out, "note: %s\n", n.c_str());
  std::fprintf(out, "results: %s (wall %.0f s)\n", r.config.outDir.c_str(), r.wallSeconds);
}

}  // namespace tcvol::bench
