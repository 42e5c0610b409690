#include "ui/offscreen_context.h"

#include <dlfcn.h>
#include <sys/mman.h>

#include <string>

#include <GL/osmesa.h>

#include "renderer/error.h"

namespace tcvol::ui {

namespace {

// The few OSMesa entry points we use, from the library opened once per process.
struct OsMesa {
  decltype(&::OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) getProcAddress = nullptr;
};

const OsMesa& osmesa() {
  static const OsMesa api = [] {
    OsMesa a;
    // RTLD_LOCAL: its gl* symbols stay out of the global namespace.
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
      if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!lib) throw Error(std::string("headless rendering needs OSMesa (Debian: libosmesa6): ") + dlerror());
    a.createContextAttribs = reinterpret_cast<decltype(a.createContextAttribs)>(dlsym(lib, "OSMesaCreateContextAttribs"));
    a.makeCurrent = reinterpret_cast<decltype(a.makeCurrent)>(dlsym(lib, "OSMesaMakeCurrent"));
    a.destroyContext = reinterpret_cast<decltype(a.destroyContext)>(dlsym(lib, "OSMesaDestroyContext"));
    a.getProcAddress = reinterpret_cast<decltype(a.getProcAddress)>(dlsym(lib, "OSMesaGetProcAddress"));
    if (!a.createContextAttribs || !a.makeCurrent || !a.destroyContext || !a.getProcAddress)
      throw Error("the OSMesa library lacks OSMesaCreateContextAttribs (Mesa >= 11.2 needed)");
    return a;
  }();
  return api;
}

}  // namespace

// Mesa's software rasteriser does not survive a failed allocation (it crashes compiling
// shaders), so the address space it needs is asked for first: a reservation of kMesaHeadroom
// that fails means "out of memory" now, in one line, instead of a crash later.
static constexpr std::size_t kMesaHeadroom = std::size_t(384) << 20;

static void requireAddressSpace(std::size_t bytes) {
  void* p = ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED)
    throw Error("out of memory: the offscreen renderer needs about " + std::to_string(bytes >> 20) +
                " MiB of address space (ulimit -v)");
  ::munmap(p, bytes);
}

void OffscreenContext::requireHeadroom() const {
  requireAddressSpace(kMesaHeadroom + static_cast<std::size_t>(width_) * height_ * 4);
}

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  requireAddressSpace(kMesaHeadroom + static_cast<std::size_t>(width) * height * 4);
  const OsMesa& api = osmesa();
  // 3.3 core; no forward-compatible flag (Mesa answers with 4.5 core).
  const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE,      OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  ctx_ = api.createContextAttribs(attribs, nullptr);
  if (!ctx_) throw Error("OSMesa could not create an OpenGL 3.3 core context");
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!api.makeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    api.destroyContext(static_cast<OSMesaContext>(ctx_));
    throw Error("OSMesa could not make its context current");
  }
}

void OffscreenContext::resize(int width, int height) {
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(width) * height * 4, 0);
  if (!osmesa().makeCurrent(static_cast<OSMesaContext>(ctx_), buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw Error("OSMesa could not resize its buffer to " + std::to_string(width) + "x" + std::to_string(height));
  buffer_.swap(buffer);
  width_ = width;
  height_ = height;
}

OffscreenContext::~OffscreenContext() {
  if (!ctx_) return;
  osmesa().makeCurrent(nullptr, nullptr, 0, 0, 0);  // release the framebuffer before the context
  osmesa().destroyContext(static_cast<OSMesaContext>(ctx_));
}

void* OffscreenContext::getProc(const char* name) { return reinterpret_cast<void*>(osmesa().getProcAddress(name)); }

}  // namespace tcvol::ui

#if defined(TCVOL_SANITIZED)
// Mesa's OSMesa keeps the framebuffers it made in a list it never frees (about 500 bytes a
// process): not our leak, so LeakSanitizer skips allocations made inside libOSMesa.
// LLVM's OpenMP runtime (the clang sanitizer build) keeps its thread teams past exit too.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\nleak:libomp.so\n"; }
// Mesa's libLLVM-15, dlopened with libOSMesa, has thread-locals: where malloc places a thread's
// block of them 16 bytes past a page boundary, LLVM 14's LeakSanitizer crashes at exit unless
// it leaves __tls_get_addr alone (README.md, "The sanitizer leg"; the test binary sets the
// same and tests it).
extern "C" const char* __lsan_default_options() { return "intercept_tls_get_addr=0"; }
#endif
