#pragma once
// A float RGBA image in linear [0, 1] (docs/rendering-model.md section 7), row 0 at the top.
#include <string>
#include <vector>

namespace tcvol {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;  // 4 floats a pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0.f) {}
  // Makes this a w x h image of zeros unless it already is w x h (then its pixels are kept).
  // Keeps the allocation when the new size fits it: images redrawn every frame at changing
  // sizes then allocate only when they grow, so the heap does not fragment around them
  // (docs/architecture.md, "Memory that stays flat").
  void reshape(int w, int h) {
    if (w == width && h == height) return;
    width = w;
    height = h;
    rgba.assign(static_cast<std::size_t>(w) * h * 4, 0.f);
  }
  float* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const float* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// 8-bit PNG of round(255 clamp(C)), no gamma (stb_image_write). Alpha dropped. The write*
// functions write all or nothing (renderer/atomic_file.h); encode* give the file's bytes.
std::string encodePng(const Image& img);
void writePng(const Image& img, const std::string& path);
// An 8-bit PNG back as c / 255 (stb_image); alpha 1 where the file has none. Throws Error.
Image readPng(const std::string& path);
// Portable float map (colour "PF", little endian, bottom row first as the format says).
std::string encodePfm(const Image& img);
void writePfm(const Image& img, const std::string& path);
Image readPfm(const std::string& path);
// Side by side / red-cyan compositions for stereo and for test diffs.
Image sideBySide(const Image& left, const Image& right);
Image anaglyph(const Image& left, const Image& right);
// The same into `out`, reusing its allocation (out must not be left or right).
void sideBySide(const Image& left, const Image& right, Image& out);
void anaglyph(const Image& left, const Image& right, Image& out);
// |a - b| per channel, scaled by `gain`, for writing diff images.
Image diffImage(const Image& a, const Image& b, float gain = 10.f);

}  // namespace tcvol
