#pragma once
// Background preparation of a hierarchy (docs/lod.md, "Preparation"): the levels' grids and
// each level's TF structures (boundary cells, empty distances) are built on a worker thread
// while frames keep coming from the levels already ready. The order:
//   1. the TF structures of every level whose grid exists, coarsest first (after a TF change
//      the coarse levels are ready within a millisecond, level 0 last);
//   2. then the grids not built yet, coarsest first, each followed by its structures (at open
//      only level 0 exists: its structures come first, since each coarser level costs a
//      filter pass over level 0 of about the same time);
//   3. then, once, the `finally` job (the session's calibration), on the worker too.
// A TF change (setTransferFunction) makes every level's structures stale: the worker starts
// over at step 1 for the new TF, and structures finished for an old TF are dropped.
//
// The render thread calls take() before it plans a frame: it installs what is finished into
// its LodRenderer; it never waits. `render` (deterministic outputs) and tests wait for states
// with waitReady(). Mode::Manual runs no thread: runNext() does one job on the calling thread
// (tests step through the states deterministically).
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "lod/lod_hierarchy.h"
#include "renderer/fast_renderer.h"
#include "renderer/transfer_function.h"

namespace tcvol {

class Preparation {
 public:
  enum class Mode { Background, Manual };
  struct Options {
    Mode mode = Mode::Background;
    int threads = 0;  // OpenMP threads of the worker's builds; 0: half the cores (at least 1)
    // Called on the worker after each finished job with the levels ready for the current TF
    // (the viewer's progress, and a wake-up for its render thread).
    std::function<void(int readyLevels, int levelCount)> onProgress;
    // Run on the worker when every level is ready for the current TF, until it returns true
    // (false: it gave up because the TF changed meanwhile; it runs again once the new TF's
    // levels are ready).
    std::function<bool(const Preparation&)> finally;
  };
  // Starts preparing `lod` for `tf`, whose version (LodRenderer::newTransferFunction) is `version`.
  Preparation(std::shared_ptr<LodHierarchy> lod, const TransferFunction& tf, std::uint64_t version, Options opt);
  ~Preparation();  // stops the worker after its current job
  Preparation(const Preparation&) = delete;
  Preparation& operator=(const Preparation&) = delete;

  // A new current TF: what was prepared for the previous one is stale.
  void setTransferFunction(const TransferFunction& tf, std::uint64_t version);

  struct Result {
    int level = 0;
    std::uint64_t version = 0;
    std::shared_ptr<const TfStructures> structures;
  };
  // The structures finished since the last call (for the current TF only). Never blocks long
  // and never throws a job's failure: failure() reports it.
  std::vector<Result> take();
  // The message of the job that failed ("" while none did; bad_alloc reads "out of memory").
  // After a failure the worker runs no more jobs until the next TF, which tries again; the
  // levels ready so far stay usable. waitReady and waitAll throw it.
  std::string failure() const;
  // Waits until the level's structures for the current TF are finished (Manual: runs the jobs
  // before them here). They are also returned by the next take().
  void waitReady(int level);
  // Waits until every level is ready and the `finally` job has run.
  void waitAll();
  // Manual mode: runs the next job on this thread; false when there is none.
  bool runNext();
  // Every level's structures for the current TF are finished.
  bool allReady() const;
  // Levels whose structures for the current TF are finished.
  int readyCount() const;
  // The latest structures of each level for the current TF (null where not finished).
  std::vector<std::shared_ptr<const TfStructures>> latest() const;
  const LodHierarchy& hierarchy() const { return *lod_; }
  // The preparation is being destroyed, or the TF is no longer `version`: a long `finally`
  // job should give up.
  bool stopping() const;
  bool superseded(std::uint64_t version) const;
  std::uint64_t version() const;

 private:
  struct Job {
    enum Kind { None, Structures, Grid, Finally } kind = None;
    int level = 0;
    std::uint64_t version = 0;
    TransferFunction tf;
  };
  Job nextJob();  // under m_
  void run(const Job& j);
  void worker();
  void rethrowLocked() const;  // under m_: a job's exception, on the waiting thread

  std::shared_ptr<LodHierarchy> lod_;
  Options opt_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  TransferFunction tf_;
  std::uint64_t version_ = 0;
  std::vector<std::uint64_t> doneVersion_;  // per level: the TF version of its latest structures
  std::vector<std::shared_ptr<const TfStructures>> latest_;
  std::vector<Result> results_;
  bool finallyDone_ = false, quit_ = false;
  std::exception_ptr error_;  // a job failed (out of memory): the worker stops, waits rethrow it, a new TF clears it
  std::thread thread_;
};

}  // namespace tcvol
