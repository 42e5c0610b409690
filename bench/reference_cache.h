#pragma once
// Reference images are slow (ch2 at 512^2 takes tens of seconds a view), so the bench keeps
// them as PFM files, one per (dataset, TF, view, size, shading, reference settings). The file
// name carries a readable prefix and a 64-bit hash of every setting that changes the image,
// including a hash of the volume's contents, so a changed dataset or TF never hits a stale file.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "renderer/camera.h"
#include "renderer/image.h"
#include "renderer/transfer_function.h"
#include "renderer/volume.h"

namespace tcvol::bench {

struct ReferenceKey {
  std::string dataset;         // short name, for the file name only
  std::uint64_t volumeHash = 0;  // hashVolume(): dims, spacing, window and voxel bytes
  std::vector<TfPoint> tf;
  CameraParams view;
  int width = 0, height = 0;
  bool shading = false;
  double step = 1.0 / 16;      // the reference's step in L0
  float background[3] = {0, 0, 0};
};

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t seed = 0xcbf29ce484222325ull);
std::uint64_t hashVolume(const Volume& vol);
// The canonical text of a key (every field, fixed precision) and its hash.
std::string keyText(const ReferenceKey& k);
std::uint64_t keyHash(const ReferenceKey& k);
// e.g. "efield-256x256-flat-az060-el20-3f2a...e1.pfm"
std::string cacheFileName(const ReferenceKey& k);

class ReferenceCache {
 public:
  explicit ReferenceCache(std::string dir);  // created on the first store
  const std::string& dir() const { return dir_; }
  std::string path(const ReferenceKey& k) const;
  std::optional<Image> load(const ReferenceKey& k) const;  // nullopt when absent or unreadable
  // Writes the PFM (through a temporary file) and a .txt beside it with keyText().
  void store(const ReferenceKey& k, const Image& img) const;
  // The cached image, or render() stored and returned. Counts hits and misses.
  Image getOrRender(const ReferenceKey& k, const std::function<Image()>& render);
  int hits() const { return hits_; }
  int misses() const { return misses_; }

 private:
  std::string dir_;
  int hits_ = 0, misses_ = 0;
};

}  // namespace tcvol::bench
