#pragma once
// The one renderer interface: a frame from Settings alone (camera, size, mode, ...).
// `tcvol render`, the bench and the viewer's render worker call it for fast, reference and
// level-of-detail frames; the implementations are FastFrames and ReferenceFrames here and
// LodFrames (lod/lod_frames.h). docs/architecture.md, "The flow of one frame".
#include <memory>

#include <glm/vec3.hpp>

#include "renderer/fast_renderer.h"
#include "renderer/frame_stats.h"
#include "renderer/image.h"
#include "renderer/memory_report.h"
#include "renderer/reference_renderer.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"
#include "renderer/volume.h"

namespace tcvol {

class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  // Renders one frame of s into `out` (resized to s.width x s.height).
  virtual FrameStats render(const Settings& s, Image& out) = 0;
  // What it holds, by structure (docs/renderer.md, "Memory").
  virtual MemoryReport memory() const = 0;
};

// Fast and brute-force frames (Settings.mode fast | brute) of one FastRenderer; the stats
// carry the boundary-cell count.
class FastFrames final : public FrameRenderer {
 public:
  // The volume's normalised grid with `tf` classified.
  FastFrames(const Volume& vol, const TransferFunction& tf);
  // A grid the caller shares; the caller sets the TF through renderer().
  FastFrames(std::shared_ptr<const Grid> grid, const glm::dvec3& halfExtent);
  FrameStats render(const Settings& s, Image& out) override;
  MemoryReport memory() const override;
  FastRenderer& renderer() { return fast_; }

 private:
  FastRenderer fast_;
  glm::dvec3 halfExtent_;
  const Volume* vol_ = nullptr;  // for the report, when made from a volume
};

// Reference frames (docs/rendering-model.md section 6): double precision, every sample, whatever
// Settings.mode says.
class ReferenceFrames final : public FrameRenderer {
 public:
  ReferenceFrames(const Volume& vol, const TransferFunction& tf);
  FrameStats render(const Settings& s, Image& out) override;
  MemoryReport memory() const override;

 private:
  const Volume& vol_;
  ReferenceRenderer ref_;
  TransferFunction tf_;
  glm::dvec3 halfExtent_;
};

}  // namespace tcvol
