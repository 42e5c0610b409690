#pragma once
// The VolPack peer (Lacroute's shear-warp, Debian libvolpack1-dev) driven with our scene:
// the volume quantised to 8 bits, the TF's opacity as its classification table, the TF's
// colour (and for shading a Phong lookup table built to match the head-light of docs/rendering-model.md section 3
// model), our camera turned into VolPack's model / view / window matrices. Bench-only: it is
// linked into tcvol-peer-volpack and the tests, never into tcvol. Every mismatch with the
// rendering model is listed in bench/README.md.
#include <cstdint>
#include <vector>

#include "renderer/camera.h"
#include "renderer/image.h"
#include "renderer/transfer_function.h"
#include "renderer/volume.h"

struct _vp_context;

namespace tcvol {

class VolpackRenderer {
 public:
  // Classifies the volume (normals, opacity, run-length encoding): the preprocessing that
  // VolPack does once per TF; its wall time is preprocessMs(). Throws Error.
  VolpackRenderer(const Volume& vol, const TransferFunction& tf, bool shading, double ert);
  ~VolpackRenderer();
  VolpackRenderer(const VolpackRenderer&) = delete;
  VolpackRenderer& operator=(const VolpackRenderer&) = delete;

  double preprocessMs() const { return preprocessMs_; }
  // Renders one view into `out` (linear RGB from VolPack's 8-bit image, alpha 1). Returns the
  // frame's wall ms: matrices, shade table (shaded only) and vpRenderClassifiedVolume; the
  // 8-bit to float conversion is not counted. `shadeMs` receives the shade-table part.
  double render(const Camera& cam, Image& out, double* shadeMs = nullptr);

  // The 8-bit value VolPack wrote -> linear [0, 1]. VolPack truncates (not rounds) when it
  // stores a pixel, so a non-zero byte b stands for [b, b + 1) / 255: we take the centre.
  static float dequantise(std::uint8_t b) { return b == 0 ? 0.f : (b + 0.5f) / 255.f; }

 // One raw voxel as VolPack stores it.
  struct Voxel {
    std::uint16_t colourIndex;  // encoded normal (shaded) or the density (unshaded)
    std::uint8_t density;
    std::uint8_t pad;
  };

 private:
  void setView(const Camera& cam);

  _vp_context* vpc_ = nullptr;
  bool shading_ = false;
  int dims_[3] = {0, 0, 0};
  int maxDim_ = 1;
  double unit_ = 1;         // world length of one VolPack voxel step (the smallest spacing)
  double axisScale_[3] = {1, 1, 1};  // spacing / unit per axis (1 for isotropic volumes)
  glm::dvec3 halfExtent_{0, 0, 0};
  std::vector<float> opacity_;      // [256]
  std::vector<float> colour_;       // unshaded: [256][3]; shaded: [VP_NORM_MAX + 1][4][3]
  std::vector<float> weights_;      // shaded: [256][4]
  std::vector<std::uint8_t> pixels_;
  std::vector<Voxel> voxels_;
  int imageW_ = 0, imageH_ = 0;
  double preprocessMs_ = 0;
};

}  // namespace tcvol
