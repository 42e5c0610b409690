#include "bench/volpack_renderer.h"

#include <volpack.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <glm/geometric.hpp>

#include "renderer/clock.h"
#include "renderer/error.h"

namespace tcvol {
namespace {


// Voxel fields: 0 the colour index (see the header), 1 the 8-bit density.
using Voxel = VolpackRenderer::Voxel;
constexpr int kNormalField = 0, kDensityField = 1;
constexpr int kMaterials = 4;  // red, green, blue diffuse+ambient bases, and one white specular

void check(vpContext* vpc, vpResult r, const char* what) {
  if (r != VP_OK) throw Error(std::string("VolPack ") + what + ": " + vpGetErrorString(vpGetError(vpc)));
}

}  // namespace

VolpackRenderer::VolpackRenderer(const Volume& vol, const TransferFunction& tf, bool shading, double ert)
    : shading_(shading) {
  for (int a = 0; a < 3; ++a) {
    if (vol.dims()[a] < 2 || vol.dims()[a] > VP_MAX_VOLUME_DIM)
      throw Error("VolPack needs 2.." + std::to_string(VP_MAX_VOLUME_DIM) + " voxels per axis");
    dims_[a] = static_cast<int>(vol.dims()[a]);
  }
  maxDim_ = std::max({dims_[0], dims_[1], dims_[2]});
  const glm::dvec3 sp = vol.spacing();
  unit_ = std::min({sp.x, sp.y, sp.z});
  axisScale_[0] = sp.x / unit_;
  axisScale_[1] = sp.y / unit_;
  axisScale_[2] = sp.z / unit_;
  halfExtent_ = vol.halfExtent();
  if (!(ert > 0 && ert <= 1)) throw Error("VolPack ERT opacity must be in (0, 1]");

  // 8-bit density: our normalised value, rounded.
  const std::size_t n = vol.voxelCount();
  std::vector<std::uint8_t> density(n);
  for (std::size_t i = 0; i < n; ++i) density[i] = static_cast<std::uint8_t>(std::lround(vol.value(i) * 255.0));

  // Classification: the TF's opacity at d / 255. VolPack truncates opacity * 255 to a byte;
  // half a step added here makes that a rounding (zero stays zero: empty stays empty).
  opacity_.assign(256, 0.f);
  for (int d = 0; d < 256; ++d) {
    const double a = tf.eval(d / 255.0)[3];
    opacity_[d] = a > 0 ? static_cast<float>(std::min(1.0, a + 0.5 / 255)) : 0.f;
  }

  vpc_ = vpCreateContext();
  vpContext* vpc = vpc_;
  check(vpc, vpSetVolumeSize(vpc, dims_[0], dims_[1], dims_[2]), "volume size");
  check(vpc, vpSetVoxelSize(vpc, sizeof(Voxel), 2, 2, 1), "voxel size");
  // VolPack indexes its colour table with a 2-byte field: the encoded normal when shaded, a
  // copy of the density when not.
  check(vpc, vpSetVoxelField(vpc, kNormalField, sizeof(std::uint16_t), offsetof(Voxel, colourIndex), shading ? VP_NORM_MAX : 255),
        "colour index field");
  check(vpc, vpSetVoxelField(vpc, kDensityField, sizeof(std::uint8_t), offsetof(Voxel, density), 255), "density field");
  check(vpc, vpSetClassifierTable(vpc, 0, kDensityField, opacity_.data(), static_cast<int>(opacity_.size() * sizeof(float))),
        "classifier table");
  check(vpc, vpSetd(vpc, VP_MIN_VOXEL_OPACITY, 0.0), "min voxel opacity");  // keep every voxel with opacity > 0
  check(vpc, vpSetd(vpc, VP_MAX_RAY_OPACITY, ert), "max ray opacity");

  if (shading) {
    // The contract's c (ka + kd |n.l|) + ks |n.h|^p as a mixture of four materials: three
    // colour bases weighted by the TF's r, g, b, and a white specular one with weight 1.
    colour_.assign(static_cast<std::size_t>(VP_NORM_MAX + 1) * kMaterials * 3, 0.f);
    weights_.assign(256 * kMaterials, 0.f);
    for (int d = 0; d < 256; ++d) {
      auto c = tf.eval(d / 255.0);
      for (int m = 0; m < 3; ++m) weights_[d * kMaterials + m] = static_cast<float>(c[m]);
      weights_[d * kMaterials + 3] = 1.f;
    }
    check(vpc, vpSetLookupShader(vpc, 3, kMaterials, kNormalField, colour_.data(), static_cast<int>(colour_.size() * sizeof(float)),
                                 kDensityField, weights_.data(), static_cast<int>(weights_.size() * sizeof(float))),
          "lookup shader");
    for (int m = 0; m < 3; ++m) {
      double amb[3] = {0, 0, 0}, dif[3] = {0, 0, 0};
      amb[m] = 0.3;
      dif[m] = 0.7;
      check(vpc, vpSetMaterial(vpc, VP_MATERIAL0 + m, VP_AMBIENT, VP_BOTH_SIDES, amb[0], amb[1], amb[2]), "material");
      check(vpc, vpSetMaterial(vpc, VP_MATERIAL0 + m, VP_DIFFUSE, VP_BOTH_SIDES, dif[0], dif[1], dif[2]), "material");
      check(vpc, vpSetMaterial(vpc, VP_MATERIAL0 + m, VP_SPECULAR, VP_BOTH_SIDES, 0, 0, 0), "material");
    }
    check(vpc, vpSetMaterial(vpc, VP_MATERIAL0 + 3, VP_AMBIENT, VP_BOTH_SIDES, 0, 0, 0), "material");
    check(vpc, vpSetMaterial(vpc, VP_MATERIAL0 + 3, VP_DIFFUSE, VP_BOTH_SIDES, 0, 0, 0), "material");
    check(vpc, vpSetMaterial(vpc, VP_MATERIAL0 + 3, VP_SPECULAR, VP_BOTH_SIDES, 0.2, 0.2, 0.2), "material");
    check(vpc, vpSetMaterial(vpc, VP_MATERIAL0 + 3, VP_SHINYNESS, VP_BOTH_SIDES, 20, 0, 0), "material");
    // Head-light: VolPack's shade table puts the viewer at +z of the world (eye) frame; with
    // the model matrix at identity, a light toward +z is the viewer's direction, so l = h = v.
    check(vpc, vpCurrentMatrix(vpc, VP_MODEL), "current matrix");
    check(vpc, vpIdentityMatrix(vpc), "identity");
    check(vpc, vpSetLight(vpc, VP_LIGHT0, VP_DIRECTION, 0, 0, 1), "light");
    check(vpc, vpSetLight(vpc, VP_LIGHT0, VP_COLOR, 1, 1, 1), "light");
    check(vpc, vpEnable(vpc, VP_LIGHT0, 1), "light");
    check(vpc, vpEnable(vpc, VP_LIGHT_BOTH_SIDES, 1), "two-sided light");  // |n.l|, |n.h|
  } else {
    colour_.assign(256 * 3, 0.f);
    for (int d = 0; d < 256; ++d) {
      auto c = tf.eval(d / 255.0);
      for (int k = 0; k < 3; ++k) colour_[d * 3 + k] = static_cast<float>(255.0 * c[k]);
    }
    check(vpc, vpSetLookupShader(vpc, 3, 1, kNormalField, colour_.data(), static_cast<int>(colour_.size() * sizeof(float)), 0,
                                 nullptr, 0),
          "lookup shader");
  }

  // Preprocessing: normals from the 8-bit densities, classification, run-length encoding.
  auto t0 = Clock::now();
  voxels_.resize(n);
  const int bytes = static_cast<int>(n * sizeof(Voxel));
  check(vpc, vpSetRawVoxels(vpc, voxels_.data(), bytes, sizeof(Voxel), dims_[0] * static_cast<int>(sizeof(Voxel)),
                            dims_[0] * dims_[1] * static_cast<int>(sizeof(Voxel))),
        "raw voxels");
  if (shading) {
    check(vpc, vpVolumeNormals(vpc, density.data(), static_cast<int>(n), kDensityField, VP_SKIP_FIELD, kNormalField), "normals");
  } else {
    for (std::size_t i = 0; i < n; ++i) voxels_[i] = Voxel{density[i], density[i], 0};
  }
  check(vpc, vpClassifyVolume(vpc), "classification");
  preprocessMs_ = msSince(t0);
}

VolpackRenderer::~VolpackRenderer() {
  if (vpc_) vpDestroyContext(vpc_);
}

void VolpackRenderer::setView(const Camera& cam) {
  vpContext* vpc = vpc_;
  // VolPack's object space: voxel index i at (i - n/2) / maxDim on each axis (its prematrix),
  // half a voxel off the contract's (i - (n-1)/2). World (in units of unit_ * maxDim):
  // p = S (x_obj + h / maxDim) with S the per-axis spacing ratio and h = (1/2, 1/2, 1/2).
  // Eye space = our (u, v, d) frame. The model matrix must stay a pure rotation for isotropic
  // volumes (VolPack's shade table inverts it to find the viewer and the light), so the
  // half-voxel shift goes into the view matrix.
  const glm::dvec3 rows[3] = {cam.u, cam.v, cam.d};
  vpMatrix4 model, view;
  std::memset(model, 0, sizeof(model));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) model[r][c] = rows[r][c] * axisScale_[c];
  model[3][3] = 1;
  vpIdentity4(view);
  for (int r = 0; r < 3; ++r) {
    double t = 0;
    for (int c = 0; c < 3; ++c) t += model[r][c] * 0.5 / maxDim_;
    view[r][3] = t;
  }
  check(vpc, vpCurrentMatrix(vpc, VP_MODEL), "current matrix");
  check(vpc, vpSetMatrix(vpc, model), "model matrix");
  check(vpc, vpCurrentMatrix(vpc, VP_VIEW), "current matrix");
  check(vpc, vpSetMatrix(vpc, view), "view matrix");

  // Window (vpWindow's parallel matrix): VolPack samples output pixel x at viewport coordinate x (not x + 1/2) and stores
  // row 0 at the bottom (viewport y up). Eye units are world / (unit_ * maxDim); the window is
  // W x H pixels of cam.scale world units, centred half a pixel off (and by the pan) so that
  // VolPack's pixel (x, j) samples the ray of our pixel (x, H - 1 - j).
  const double k = 1.0 / (unit_ * maxDim_);
  const double s = cam.scale * k;
  const double cx = (0.5 - cam.panX) * s, cy = (0.5 + cam.panY) * s;
  const double halfW = 0.5 * cam.width * s, halfH = 0.5 * cam.height * s;
  // Depth: VolPack composites as if the viewer sat toward -z of what vpWindow calls eye space
  // (a two-blob test shows the back one in front otherwise), while its shade table puts the
  // viewer at +z. So the projection is vpWindow's parallel matrix with the z row negated,
  // set directly (vpWindow rejects near > far).
  const double depth = 2 * glm::length(halfExtent_) * k + 1;
  vpMatrix4 proj;
  vpIdentity4(proj);
  proj[0][0] = 1 / halfW;
  proj[0][3] = -cx / halfW;
  proj[1][1] = 1 / halfH;
  proj[1][3] = -cy / halfH;
  proj[2][2] = -1 / depth;
  check(vpc, vpCurrentMatrix(vpc, VP_PROJECT), "current matrix");
  check(vpc, vpSetMatrix(vpc, proj), "projection matrix");
  check(vpc, vpCurrentMatrix(vpc, VP_MODEL), "current matrix");
}

double VolpackRenderer::render(const Camera& cam, Image& out, double* shadeMs) {
  vpContext* vpc = vpc_;
  if (cam.width != imageW_ || cam.height != imageH_) {
    imageW_ = cam.width;
    imageH_ = cam.height;
    pixels_.assign(static_cast<std::size_t>(imageW_) * imageH_ * 3, 0);
    check(vpc, vpSetImage(vpc, pixels_.data(), imageW_, imageH_, imageW_ * 3, VP_RGB), "image");
  }
  auto t0 = Clock::now();
  setView(cam);
  double shade = 0;
  if (shading_) {
    auto ts = Clock::now();
    check(vpc, vpShadeTable(vpc), "shade table");
    // The zero-gradient entries (normal index 0 and 1): VolPack gives them the ambient term
    // only; the contract keeps the unshaded colour there.
    for (int z = 0; z < 2; ++z)
      for (int m = 0; m < kMaterials; ++m)
        for (int c = 0; c < 3; ++c) colour_[(static_cast<std::size_t>(z) * kMaterials + m) * 3 + c] = (m == c) ? 255.f : 0.f;
    shade = msSince(ts);
  }
  check(vpc, vpRenderClassifiedVolume(vpc), "render");
  const double ms = msSince(t0);
  if (shadeMs) *shadeMs = shade;

  if (out.width != imageW_ || out.height != imageH_) out = Image(imageW_, imageH_);
  for (int j = 0; j < imageH_; ++j) {
    const std::uint8_t* src = &pixels_[static_cast<std::size_t>(j) * imageW_ * 3];
    for (int x = 0; x < imageW_; ++x) {
      float* p = out.pixel(x, imageH_ - 1 - j);
      for (int c = 0; c < 3; ++c) p[c] = dequantise(src[x * 3 + c]);
      p[3] = 1;
    }
  }
  return ms;
}

}  // namespace tcvol
