// Sanitizer defaults for the test binary (compiled in only with TCVOL_SANITIZE=ON).
//
// teem 1.12 (Debian's libteem) leaks its gzip stream state when a gzip-encoded NRRD fails to
// decompress (truncated or corrupt data): _nrrdEncodingGzip_read returns on the error
// without closing what _nrrdGzOpen allocated. That leak is in the library's error path, so it
// is suppressed here by teem's function names; the slow unwinder is needed because teem and
// zlib are built without frame pointers, so the fast one cannot see those names.
// LLVM's OpenMP runtime (libomp, the sanitizer build's clang) keeps the thread teams it made
// for a parallel region past exit: LeakSanitizer reports them, so allocations made inside
// libomp are skipped too (the tcvol binary's list is in ui/offscreen_context.cpp).
// intercept_tls_get_addr=0: LLVM 14's LeakSanitizer crashes on a dlopened library's
// thread-local block that malloc placed 16 bytes past a page boundary (README.md, "The
// sanitizer leg"); the test below makes one. The tcvol binary sets the same.
#if defined(TCVOL_SANITIZED)
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sanitizer/lsan_interface.h>

#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }
extern "C" const char* __lsan_default_options() { return "intercept_tls_get_addr=0"; }
extern "C" const char* __lsan_default_suppressions() {
  return "leak:_nrrdGzOpen\n"
         "leak:_nrrdGzRead\n"
         "leak:libomp.so\n";
}

namespace {

using DynamicTlsSlot = void** (*)();

// In a fresh thread: `fill` mallocs of the block's size first (they shift where the block
// lands), then the thread's first access to the module's thread-local, which makes glibc
// malloc its block. Where that block starts 16 bytes past a page, a heap block is put in it
// (referenced from nowhere else) and true is returned. Not inlined: the waiting thread's frame
// keeps no copy of the block's address.
[[gnu::noinline]] bool touchDynamicTls(DynamicTlsSlot slot, int fill) {
  std::vector<void*> filler;
  for (int i = 0; i < fill; ++i) filler.push_back(std::malloc(24));
  void** block = slot();
  for (void* p : filler) std::free(p);
  if ((reinterpret_cast<std::uintptr_t>(block) & 4095) != 16) return false;
  block[0] = std::malloc(64);
  return true;
}

}  // namespace

// LLVM 14's __tls_get_addr interceptor takes such a block for a glibc 2.19 one and reads the
// allocator's chunk header before it as the block's bounds; the leak check's tracer then scans
// that bogus range and dies ("Tracer caught signal 11"). With the defaults above the check
// runs, and the heap block held only by the thread-local is not reported as leaked (the
// process would end with the leak report otherwise).
TEST(SanitizerDefaults, LeakCheckSurvivesADynamicTlsBlockAtPageOffset16) {
  void* lib = ::dlopen(TCVOL_DYNAMIC_TLS_MODULE, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(lib, nullptr) << ::dlerror();
  const auto slot = reinterpret_cast<DynamicTlsSlot>(::dlsym(lib, "tcvol_dynamic_tls_slot"));
  ASSERT_NE(slot, nullptr) << ::dlerror();
  std::mutex m;
  std::condition_variable cv;
  bool checked = false, hit = false, done = false;
  std::thread keeper;  // the thread whose block is at the offset, alive through the check
  // The fillers move the block from try to try; ASan gives 24 bytes a 48-byte chunk, and one
  // chunk in 256 starts a page (found within the first 256 tries here).
  for (int i = 0; i < 4096 && !hit; ++i) {
    checked = false;
    std::thread t([&, i] {
      const bool h = touchDynamicTls(slot, i % 512);
      std::unique_lock lock(m);
      hit = h;
      checked = true;
      cv.notify_all();
      if (!h) return;
      cv.wait(lock, [&] { return done; });
      std::free(slot()[0]);
    });
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return checked; });
    if (hit) {
      keeper = std::move(t);
    } else {
      lock.unlock();
      t.join();
    }
  }
  ASSERT_TRUE(hit) << "no thread's block started 16 bytes past a page";
  __lsan_do_leak_check();  // ends the process on a leak or a tracer crash
  {
    std::lock_guard lock(m);
    done = true;
  }
  cv.notify_all();
  keeper.join();
}
#endif
