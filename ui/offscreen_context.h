#pragma once
// An OSMesa offscreen OpenGL context (3.3 core requested; Mesa gives 4.5 core) drawing into
// a buffer in memory: the headless viewer and the screenshot tests need no display.
// libOSMesa.so.8 is opened at run time, never linked, so the same executable can also
// open a GLFW window with the system libGL (style.md, "Known trap").
#include <cstdint>
#include <vector>

namespace tcvol::ui {

class OffscreenContext {
 public:
  OffscreenContext(int width, int height);  // throws Error (no OSMesa, no context)
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // A new colour buffer of w x h (the "window" was resized).
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  // For gl::load: OSMesaGetProcAddress of the opened library.
  static void* getProc(const char* name);
  // Throws Error ("out of memory") unless the address space Mesa may need for the next GL
  // work (compiling a shader variant, a read-back) is still free: Mesa's software rasteriser
  // crashes on a failed allocation instead of reporting it. Called before every frame's GL
  // work and every read-back, since the renderer's own allocations grow after the start.
  void requireHeadroom() const;

 private:
  int width_, height_;
  void* ctx_ = nullptr;
  std::vector<std::uint8_t> buffer_;  // RGBA8, the context's colour buffer
};

}  // namespace tcvol::ui
