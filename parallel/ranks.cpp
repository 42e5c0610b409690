#include "parallel/ranks.h"

#include <cstdlib>

#include <mpi.h>

namespace tcvol {

bool Ranks::launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

namespace {
Ranks* gActive = nullptr;
}

Ranks* Ranks::active() { return gActive; }

Ranks::Ranks() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) throw Error("MPI_Init failed");
  // Errors come back as codes (checked below), not as an abort of the whole job.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  gActive = this;
}

Ranks::~Ranks() {
  gActive = nullptr;
  MPI_Finalize();
}

void Ranks::check(const std::string& localError) {
  // The lowest failing rank (size_ when none), then its message's length and bytes.
  int mine = localError.empty() ? size_ : rank_, first = size_;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size_) return;
  // Did every rank fail with the same message? Then it is the run's, not one rank's.
  int failed = localError.empty() ? 0 : 1, failures = 0;
  MPI_Allreduce(&failed, &failures, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  int len = rank_ == first ? static_cast<int>(localError.size()) : 0;
  MPI_Bcast(&len, 1, MPI_INT, first, MPI_COMM_WORLD);
  std::string msg(static_cast<std::size_t>(len), '\0');
  if (rank_ == first) msg = localError;
  MPI_Bcast(msg.data(), len, MPI_CHAR, first, MPI_COMM_WORLD);
  int same = localError == msg ? 1 : 0, allSame = 0;
  MPI_Allreduce(&same, &allSame, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (failures == size_ && allSame) throw RankFailure(msg);
  throw RankFailure("rank " + std::to_string(first) + " of " + std::to_string(size_) + ": " + msg);
}

std::vector<double> Ranks::gather(double v) const {
  std::vector<double> all(rank_ == 0 ? static_cast<std::size_t>(size_) : 0);
  MPI_Gather(&v, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

double Ranks::max(double v) const {
  double r = v;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return r;
}

double Ranks::sum(double v) const {
  double r = v;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return r;
}

std::vector<double> Ranks::max(const std::vector<double>& v) const {
  std::vector<double> r(v.size());
  MPI_Allreduce(v.data(), r.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return r;
}

void Ranks::broadcast(std::vector<double>& v) const {
  unsigned long long n = v.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  v.resize(static_cast<std::size_t>(n));
  MPI_Bcast(v.data(), static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

void Ranks::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

}  // namespace tcvol
