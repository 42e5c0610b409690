#pragma once
// Sort-last compositing of the ranks' partial images by IceT (docs/parallel-ranks.md): each
// rank's image is premultiplied RGBA (colour already weighted by opacity, background 0),
// blended by IceT's ordered composite ("over", front to back in the order given), and rank 0
// adds the background as the traversal does (C + (1 - A) bg), so that one rank gives the
// single-process image bit for bit.
#include <memory>
#include <string>
#include <vector>

#include "renderer/image.h"

namespace tcvol {

enum class CompositeFormat { Float, U8 };  // RGBA float (16 bytes a pixel) or 8-bit (4 bytes)

class IceTCompositor {
 public:
  explicit IceTCompositor(CompositeFormat format = CompositeFormat::Float);  // on MPI_COMM_WORLD
  ~IceTCompositor();
  IceTCompositor(const IceTCompositor&) = delete;
  IceTCompositor& operator=(const IceTCompositor&) = delete;

  // Collective: every rank calls it with its partial image (all the same size) and the same
  // order (ranks front to back, a permutation of 0..size-1). On rank 0, `out` becomes the
  // composited image over `background`; elsewhere it is left empty.
  void composite(const Image& partial, const std::vector<int>& order, const float background[3], Image& out);
  // IceT's names of the strategies it used (e.g. "Sequential" / "Automatic").
  std::string strategyName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcvol
