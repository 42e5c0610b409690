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
#if defined(TCVOL_SANITIZED)
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }
extern "C" const char* __lsan_default_suppressions() {
  return "leak:_nrrdGzOpen\n"
         "leak:_nrrdGzRead\n"
         "leak:libomp.so\n";
}
#endif
