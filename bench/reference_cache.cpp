#include "bench/reference_cache.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "renderer/atomic_file.h"
#include "renderer/error.h"

namespace tcvol::bench {
namespace fs = std::filesystem;

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t hashVolume(const Volume& vol) {
  char head[256];
  const int n = std::snprintf(head, sizeof(head), "%s %lld %lld %lld %.17g %.17g %.17g %.17g %.17g", voxelTypeName(vol.type()),
                              static_cast<long long>(vol.nx()), static_cast<long long>(vol.ny()),
                              static_cast<long long>(vol.nz()), vol.spacing().x, vol.spacing().y, vol.spacing().z,
                              vol.windowLo(), vol.windowHi());
  std::uint64_t h = fnv1a(head, static_cast<std::size_t>(n));
  return fnv1a(vol.bytes(), vol.byteCount(), h);
}

std::string keyText(const ReferenceKey& k) {
  // Version 1 of the key; bump it when the reference renderer's output changes meaning.
  std::string s = "tcvol-reference v1\n";
  char buf[512];
  std::snprintf(buf, sizeof(buf), "dataset %s\nvolume %016llx\nsize %dx%d\nshading %d\nstep %.17g\nbackground %.9g %.9g %.9g\n",
                k.dataset.c_str(), static_cast<unsigned long long>(k.volumeHash), k.width, k.height, k.shading ? 1 : 0,
                k.step, k.background[0], k.background[1], k.background[2]);
  s += buf;
  std::snprintf(buf, sizeof(buf), "view az %.17g el %.17g roll %.17g zoom %.17g pan %.17g %.17g\n", k.view.azimuth,
                k.view.elevation, k.view.roll, k.view.zoom, k.view.panX, k.view.panY);
  s += buf;
  for (const auto& p : k.tf) {
    std::snprintf(buf, sizeof(buf), "tf %.17g %.17g %.17g %.17g %.17g\n", p.v, p.r, p.g, p.b, p.a);
    s += buf;
  }
  return s;
}

std::uint64_t keyHash(const ReferenceKey& k) {
  const std::string t = keyText(k);
  return fnv1a(t.data(), t.size());
}

std::string cacheFileName(const ReferenceKey& k) {
  std::string name;
  for (char c : k.dataset) name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  if (name.empty()) name = "volume";
  char buf[160];
  std::snprintf(buf, sizeof(buf), "-%dx%d-%s-az%03ld-el%ld-%016llx.pfm", k.width, k.height, k.shading ? "shaded" : "flat",
                std::lround(k.view.azimuth), std::lround(k.view.elevation), static_cast<unsigned long long>(keyHash(k)));
  return name + buf;
}

ReferenceCache::ReferenceCache(std::string dir) : dir_(std::move(dir)) {}

std::string ReferenceCache::path(const ReferenceKey& k) const { return (fs::path(dir_) / cacheFileName(k)).string(); }

std::optional<Image> ReferenceCache::load(const ReferenceKey& k) const {
  const std::string p = path(k);
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  try {
    Image img = readPfm(p);
    if (img.width != k.width || img.height != k.height) return std::nullopt;
    return img;
  } catch (const Error&) {
    return std::nullopt;  // a truncated or foreign file: render it again
  }
}

void ReferenceCache::store(const ReferenceKey& k, const Image& img) const {
  fs::create_directories(dir_);
  const std::string p = path(k);
  writePfm(img, p);  // all or nothing (renderer/atomic_file.h)
  writeFileAtomically(fs::path(p).replace_extension(".txt").string(), keyText(k));
}

Image ReferenceCache::getOrRender(const ReferenceKey& k, const std::function<Image()>& render) {
  if (auto img = load(k)) {
    ++hits_;
    return *img;
  }
  ++misses_;
  Image img = render();
  store(k, img);
  // What the bench compares against is what a later run will load: RGB, alpha 1.
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 1.f;
  return img;
}

}  // namespace tcvol::bench
