#include "lod/preparation.h"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <new>

#include "renderer/error.h"

namespace tcvol {

Preparation::Preparation(std::shared_ptr<LodHierarchy> lod, const TransferFunction& tf, std::uint64_t version, Options opt)
    : lod_(std::move(lod)), opt_(std::move(opt)), tf_(tf), version_(version) {
  if (!lod_) throw Error("internal: a preparation needs a hierarchy");
  doneVersion_.assign(static_cast<std::size_t>(lod_->levelCount()), 0);
  latest_.resize(doneVersion_.size());
  if (opt_.threads <= 0) opt_.threads = std::max(1, omp_get_num_procs() / 2);
  if (opt_.mode == Mode::Background) thread_ = std::thread([this] { worker(); });
}

Preparation::~Preparation() {
  {
    std::lock_guard lock(m_);
    quit_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Preparation::setTransferFunction(const TransferFunction& tf, std::uint64_t version) {
  {
    std::lock_guard lock(m_);
    tf_ = tf;
    version_ = version;
    error_ = nullptr;  // a failed job may succeed for another TF, or with memory freed since
    results_.clear();
    std::fill(latest_.begin(), latest_.end(), nullptr);
  }
  cv_.notify_all();
}

Preparation::Job Preparation::nextJob() {
  Job j;
  if (error_) return j;
  const int n = lod_->levelCount();
  for (int l = n - 1; l >= 0; --l)
    if (lod_->built(l) && doneVersion_[static_cast<std::size_t>(l)] != version_) {
      j.kind = Job::Structures;
      j.level = l;
      j.version = version_;
      j.tf = tf_;
      return j;
    }
  for (int l = n - 1; l >= 1; --l)
    if (!lod_->built(l)) {
      j.kind = Job::Grid;
      j.level = l;
      return j;
    }
  if (!finallyDone_ && opt_.finally) j.kind = Job::Finally;
  return j;
}

void Preparation::run(const Job& j) {
  try {
    if (j.kind == Job::Structures) {
      auto s = TfStructures::build(lod_->grid(j.level), j.tf);
      std::lock_guard lock(m_);
      if (j.version == version_) {  // else: a newer TF came meanwhile, this one is stale
        doneVersion_[static_cast<std::size_t>(j.level)] = j.version;
        latest_[static_cast<std::size_t>(j.level)] = s;
        results_.push_back({j.level, j.version, std::move(s)});
      }
    } else if (j.kind == Job::Grid) {
      lod_->buildLevel(j.level);
    } else if (j.kind == Job::Finally) {
      const bool done = opt_.finally(*this);
      std::lock_guard lock(m_);
      finallyDone_ = done;
    }
  } catch (...) {
    std::lock_guard lock(m_);
    error_ = std::current_exception();
  }
  cv_.notify_all();
  if (opt_.onProgress) opt_.onProgress(readyCount(), lod_->levelCount());
}

void Preparation::worker() {
  omp_set_num_threads(opt_.threads);  // this thread's parallel regions only
  for (;;) {
    Job j;
    {
      std::unique_lock lock(m_);
      cv_.wait(lock, [&] {
        if (quit_) return true;
        j = nextJob();
        return j.kind != Job::None;
      });
      if (quit_) return;
    }
    run(j);
  }
}

bool Preparation::runNext() {
  if (opt_.mode != Mode::Manual) throw Error("internal: runNext is for a manual preparation");
  Job j;
  {
    std::lock_guard lock(m_);
    j = nextJob();
  }
  if (j.kind == Job::None) return false;
  run(j);
  return true;
}

void Preparation::rethrowLocked() const {
  if (error_) std::rethrow_exception(error_);
}

void Preparation::waitReady(int level) {
  if (level < 0 || level >= lod_->levelCount()) throw Error("no level " + std::to_string(level));
  auto done = [&] { return doneVersion_[static_cast<std::size_t>(level)] == version_ || error_; };
  if (opt_.mode == Mode::Manual) {
    for (;;) {
      {
        std::lock_guard lock(m_);
        rethrowLocked();
        if (done()) return;
      }
      if (!runNext()) throw Error("internal: level " + std::to_string(level) + " cannot be prepared");
    }
  }
  std::unique_lock lock(m_);
  cv_.wait(lock, done);
  rethrowLocked();
}

void Preparation::waitAll() {
  auto done = [&] {
    return error_ || (std::all_of(doneVersion_.begin(), doneVersion_.end(), [&](std::uint64_t v) { return v == version_; }) &&
                      (finallyDone_ || !opt_.finally));
  };
  if (opt_.mode == Mode::Manual) {
    while (runNext()) {
    }
    std::lock_guard lock(m_);
    rethrowLocked();
    return;
  }
  std::unique_lock lock(m_);
  cv_.wait(lock, done);
  rethrowLocked();
}

std::vector<Preparation::Result> Preparation::take() {
  std::lock_guard lock(m_);
  std::vector<Result> out;
  out.swap(results_);
  return out;
}

std::string Preparation::failure() const {
  std::lock_guard lock(m_);
  if (!error_) return {};
  try {
    std::rethrow_exception(error_);
  } catch (const std::bad_alloc&) {
    return "out of memory";
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown failure";
  }
}

bool Preparation::allReady() const {
  std::lock_guard lock(m_);
  return std::all_of(doneVersion_.begin(), doneVersion_.end(), [&](std::uint64_t v) { return v == version_; });
}

int Preparation::readyCount() const {
  std::lock_guard lock(m_);
  return static_cast<int>(std::count(doneVersion_.begin(), doneVersion_.end(), version_));
}

bool Preparation::stopping() const {
  std::lock_guard lock(m_);
  return quit_;
}

bool Preparation::superseded(std::uint64_t version) const {
  std::lock_guard lock(m_);
  return quit_ || version != version_;
}

std::uint64_t Preparation::version() const {
  std::lock_guard lock(m_);
  return version_;
}

std::vector<std::shared_ptr<const TfStructures>> Preparation::latest() const {
  std::lock_guard lock(m_);
  return latest_;
}

}  // namespace tcvol
