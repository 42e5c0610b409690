#include "io/parallel_read.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include <omp.h>

#include "renderer/error.h"
#include "renderer/parallel_guard.h"

namespace tcvol::io_detail {

void readFileBlock(int fd, std::uint64_t offset, void* dst, std::size_t n, const std::string& what, int threads,
                   std::size_t chunk) {
  if (n == 0) return;
  if (chunk == 0) throw Error("internal: a read in chunks of 0 bytes");
  const std::int64_t chunks = static_cast<std::int64_t>((n + chunk - 1) / chunk);
  const int team = std::max(1, static_cast<int>(std::min<std::int64_t>(threads > 0 ? threads : omp_get_max_threads(), chunks)));
  std::uint8_t* out = static_cast<std::uint8_t*>(dst);
  std::vector<std::size_t> got(static_cast<std::size_t>(chunks), 0);  // bytes read per chunk
  ParallelGuard guard("io.read");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(static) num_threads(team)
  for (std::int64_t c = 0; c < chunks; ++c) guard.run([&] {
    const std::size_t begin = static_cast<std::size_t>(c) * chunk, end = std::min(n, begin + chunk);
    std::size_t at = begin;
    while (at < end) {
      const ssize_t r = ::pread(fd, out + at, end - at, static_cast<off_t>(offset + at));
      if (r < 0) {
        if (errno == EINTR) continue;
        throw Error(what + "reading the data failed: " + std::strerror(errno));
      }
      if (r == 0) break;  // end of file
      at += static_cast<std::size_t>(r);
    }
    got[static_cast<std::size_t>(c)] = at - begin;
  });
  guard.rethrow();
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::size_t begin = static_cast<std::size_t>(c) * chunk;
    if (got[static_cast<std::size_t>(c)] < std::min(chunk, n - begin))
      throw Error(what + "the file ends after " + std::to_string(begin + got[static_cast<std::size_t>(c)]) + " of the " +
                  std::to_string(n) + " bytes of voxel data (was it truncated while being read?)");
  }
}

}  // namespace tcvol::io_detail
