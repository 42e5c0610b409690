// A loadable module with one thread-local, for tests/test_sanitizer_defaults.cpp: dlopened,
// its thread-local lives in glibc's dynamic TLS, a block that glibc mallocs for each thread on
// the thread's first access (24 bytes, as Mesa's libLLVM-15 has).
namespace {
thread_local void* slot[3];
}

extern "C" void** tcvol_dynamic_tls_slot() { return slot; }
