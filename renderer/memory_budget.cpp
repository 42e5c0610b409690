#include "renderer/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "renderer/error.h"

namespace tcvol {

namespace {

std::uint64_t parseBytes(const std::string& text) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used);
  } catch (const std::exception&) {
    throw Error("TCVOL_MAX_MEMORY must be a number of bytes (with an optional K, M or G), got '" + text + "'");
  }
  std::string suffix = text.substr(used);
  std::uint64_t mul = 1;
  if (suffix == "K" || suffix == "k") mul = 1ull << 10;
  else if (suffix == "M" || suffix == "m") mul = 1ull << 20;
  else if (suffix == "G" || suffix == "g") mul = 1ull << 30;
  else if (!suffix.empty())
    throw Error("TCVOL_MAX_MEMORY must be a number of bytes (with an optional K, M or G), got '" + text + "'");
  if (v == 0 || v > UINT64_MAX / mul) throw Error("TCVOL_MAX_MEMORY out of range: '" + text + "'");
  return v * mul;
}

std::string mib(std::uint64_t b) { return std::to_string((b + (1u << 20) - 1) >> 20) + " MiB"; }

}  // namespace

std::uint64_t memoryCeiling() {
  if (const char* env = std::getenv("TCVOL_MAX_MEMORY"); env && *env) return parseBytes(env);
  std::uint64_t limit = UINT64_MAX;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) limit = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  struct rlimit rl {};
  if (::getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) limit = std::min<std::uint64_t>(limit, rl.rlim_cur);
  std::ifstream cg("/sys/fs/cgroup/memory.max");
  std::string text;
  if (cg >> text && text != "max") {
    try {
      limit = std::min<std::uint64_t>(limit, std::stoull(text));
    } catch (const std::exception&) {
    }
  }
  return limit;
}

void requireMemory(std::uint64_t bytes, const std::string& what) {
  const std::uint64_t ceiling = memoryCeiling();
  if (bytes > ceiling)
    throw Error("out of memory: " + what + " needs " + mib(bytes) + ", the limit is " + mib(ceiling) +
                " (physical memory, ulimit -v or TCVOL_MAX_MEMORY)");
}

std::uint64_t plannedFrameBytes(int width, int height, int threads) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(std::max(width, 0)) * static_cast<std::uint64_t>(std::max(height, 0));
  return pixels * (4 * sizeof(float) + 2 * sizeof(float) * static_cast<std::uint64_t>(std::max(threads, 1)));
}

void requireThreads(int threads) {
  static std::atomic<int> started{1};  // the calling thread
  if (threads <= started.load()) return;
  // threads - 1 helpers alive together (the calling thread is the team's first), with the
  // default stack size the OpenMP runtime uses too; then released and joined.
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  std::vector<std::thread> helpers;
  std::string why;
  try {
    helpers.reserve(static_cast<std::size_t>(threads - 1));
    for (int i = 1; i < threads; ++i)
      helpers.emplace_back([&] {
        std::unique_lock lock(m);
        cv.wait(lock, [&] { return release; });
      });
  } catch (const std::system_error& e) {
    why = e.code().message();
  } catch (const std::bad_alloc&) {
    why = "out of memory";
  }
  {
    std::lock_guard lock(m);
    release = true;
  }
  cv.notify_all();
  const int ran = static_cast<int>(helpers.size()) + 1;
  for (auto& t : helpers) t.join();
  if (!why.empty())
    throw Error("cannot start " + std::to_string(threads) + " threads: only " + std::to_string(ran) + " could run at once (" +
                why + "; ulimit -v and ulimit -u limit them): use fewer --threads");
  int known = started.load();
  while (known < threads && !started.compare_exchange_weak(known, threads)) {
  }
}

}  // namespace tcvol
