#include "renderer/image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <cerrno>
#include <memory>

#include <stb_image.h>
#include <stb_image_write.h>

#include "renderer/atomic_file.h"
#include "renderer/error.h"
#include "renderer/input_file.h"

namespace tcvol {

std::string encodePng(const Image& img) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(img.width) * img.height * 3);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      float x = std::clamp(img.rgba[i * 4 + c], 0.f, 1.f);
      rgb[i * 3 + c] = static_cast<std::uint8_t>(std::lround(255.f * x));
    }
  std::string bytes;
  auto append = [](void* ctx, void* data, int n) { static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), n); };
  if (!stbi_write_png_to_func(append, &bytes, img.width, img.height, 3, rgb.data(), img.width * 3))
    throw Error("cannot encode a " + std::to_string(img.width) + "x" + std::to_string(img.height) + " PNG");
  return bytes;
}

void writePng(const Image& img, const std::string& path) { writeFileAtomically(path, encodePng(img)); }

Image readPng(const std::string& path) {
  int w = 0, h = 0, n = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> px(stbi_load(path.c_str(), &w, &h, &n, 4), stbi_image_free);
  if (!px) throw Error("cannot read PNG '" + path + "': " + (stbi_failure_reason() ? stbi_failure_reason() : "unknown error"));
  Image img(w, h);
  for (std::size_t i = 0, k = static_cast<std::size_t>(w) * h * 4; i < k; ++i) img.rgba[i] = px.get()[i] / 255.f;
  return img;
}

std::string encodePfm(const Image& img) {
  std::string bytes = "PF\n" + std::to_string(img.width) + ' ' + std::to_string(img.height) + "\n-1.0\n";
  const std::size_t header = bytes.size(), rowBytes = static_cast<std::size_t>(img.width) * 3 * sizeof(float);
  bytes.resize(header + rowBytes * img.height);
  std::vector<float> row(static_cast<std::size_t>(img.width) * 3);
  for (int y = img.height - 1; y >= 0; --y) {
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) row[x * 3 + c] = img.pixel(x, y)[c];
    std::memcpy(&bytes[header + rowBytes * (img.height - 1 - y)], row.data(), rowBytes);
  }
  return bytes;
}

void writePfm(const Image& img, const std::string& path) { writeFileAtomically(path, encodePfm(img)); }

Image readPfm(const std::string& path) {
  requireRegularFile(path, "PFM");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("cannot open PFM '" + path + "': " + std::strerror(errno));
  std::string magic;
  int w = 0, h = 0;
  double scale = 0;
  f >> std::setw(3) >> magic >> w >> h >> scale;
  f.get();
  if (!f || (magic != "PF" && magic != "Pf") || w <= 0 || h <= 0 || w > 65536 || h > 65536 || scale == 0 ||
      !std::isfinite(scale))
    throw Error("'" + path + "' is not a PFM image");
  const int ch = magic == "PF" ? 3 : 1;
  // The data the header promises must be in the file before anything is allocated for it.
  const std::uint64_t need = static_cast<std::uint64_t>(w) * h * ch * sizeof(float);
  const std::uint64_t have = std::filesystem::file_size(path) - static_cast<std::uint64_t>(f.tellg());
  if (have < need)
    throw Error("PFM '" + path + "' is truncated: " + std::to_string(w) + "x" + std::to_string(h) + " needs " +
                std::to_string(need) + " bytes of data, the file has " + std::to_string(have));
  Image img(w, h);
  std::vector<float> row(static_cast<std::size_t>(w) * ch);
  for (int y = h - 1; y >= 0; --y) {
    if (!f.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float))))
      throw Error("PFM '" + path + "' is truncated");
    if (scale > 0)  // big endian data
      for (auto& v : row) {
        std::uint32_t b;
        std::memcpy(&b, &v, 4);
        b = __builtin_bswap32(b);
        std::memcpy(&v, &b, 4);
      }
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = row[x * ch + (ch == 3 ? c : 0)];
      p[3] = 1;
    }
  }
  return img;
}

Image sideBySide(const Image& l, const Image& r) {
  Image out;
  sideBySide(l, r, out);
  return out;
}

void sideBySide(const Image& l, const Image& r, Image& out) {
  out.reshape(l.width + r.width, std::max(l.height, r.height));
  std::fill(out.rgba.begin(), out.rgba.end(), 0.f);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < l.width && y < l.height; ++x) std::memcpy(out.pixel(x, y), l.pixel(x, y), 16);
    for (int x = 0; x < r.width && y < r.height; ++x) std::memcpy(out.pixel(l.width + x, y), r.pixel(x, y), 16);
  }
}

Image anaglyph(const Image& l, const Image& r) {
  Image out;
  anaglyph(l, r, out);
  return out;
}

void anaglyph(const Image& l, const Image& r, Image& out) {
  out.reshape(l.width, l.height);
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.width; ++x) {
      const float* a = l.pixel(x, y);
      const float* b = r.pixel(x, y);
      float la = 0.299f * a[0] + 0.587f * a[1] + 0.114f * a[2];
      float lb = 0.299f * b[0] + 0.587f * b[1] + 0.114f * b[2];
      float* o = out.pixel(x, y);
      o[0] = la;  // left eye behind the red filter
      o[1] = lb;
      o[2] = lb;
      o[3] = 1;
    }
}

Image diffImage(const Image& a, const Image& b, float gain) {
  Image out(a.width, a.height);
  for (std::size_t i = 0; i < out.rgba.size(); ++i) out.rgba[i] = std::min(1.f, gain * std::abs(a.rgba[i] - b.rgba[i]));
  for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 1;
  return out;
}

}  // namespace tcvol
