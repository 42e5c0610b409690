#pragma once
// The MPI ranks of one `tcvol render` under mpirun (docs/parallel-ranks.md). Every step that
// may fail on one rank alone (reading its part, preparing, rendering, writing on rank 0) runs
// through step(): each rank catches its own failure, then all ranks take part in one
// collective check, so a failure on any rank makes every rank stop at the same point with the
// message of the lowest failing rank, never a rank left waiting in a collective call.
#include <string>
#include <vector>

#include "renderer/error.h"

namespace tcvol {

// Thrown on every rank by a failed step; rank 0 prints it (app/commands.cpp).
class RankFailure : public Error {
 public:
  using Error::Error;
};

class Ranks {
 public:
  // True when this process was started by mpirun / mpiexec (OpenMPI, MPICH or a PMIx launcher).
  static bool launched();
  // The process's ranks while a Ranks object exists (app/commands.cpp makes it under
  // mpirun), else nullptr.
  static Ranks* active();
  Ranks();  // MPI_Init_thread (funneled: OpenMP threads inside a rank, MPI on its main thread)
  ~Ranks();  // MPI_Finalize
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Runs f on this rank, then the collective check: throws RankFailure on every rank when f
  // threw on any ("rank R: message" of the lowest failing rank; just the message when every
  // rank failed with the same one, such as a bad flag).
  template <class F>
  void step(F&& f) {
    std::string err;
    try {
      f();
    } catch (const std::bad_alloc&) {
      err = "out of memory";
    } catch (const std::exception& e) {
      err = e.what();
      if (err.empty()) err = "unknown failure";
    }
    check(err);
  }
  void check(const std::string& localError);

  // Collectives on doubles: every rank's value on rank 0 (empty elsewhere), the maximum and
  // the sum on every rank.
  std::vector<double> gather(double v) const;
  double max(double v) const;
  double sum(double v) const;
  // The element-wise maximum of every rank's `v` (the same length on every rank), on every rank.
  std::vector<double> max(const std::vector<double>& v) const;
  // Rank 0's `v` on every rank (resized to its length).
  void broadcast(std::vector<double>& v) const;
  void barrier() const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace tcvol
