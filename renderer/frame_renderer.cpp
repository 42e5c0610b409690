#include "renderer/frame_renderer.h"

#include "renderer/camera.h"
#include "renderer/grid.h"

namespace tcvol {

namespace {
// A renderer of `grid` with `tf`'s structures (no default TF's built first).
FastRenderer withStructures(std::shared_ptr<const Grid> grid, const TransferFunction& tf) {
  auto s = TfStructures::build(*grid, tf);
  return FastRenderer(std::move(grid), std::move(s));
}
}  // namespace

FastFrames::FastFrames(const Volume& vol, const TransferFunction& tf)
    : fast_(withStructures(std::make_shared<Grid>(normalisedGrid(vol)), tf)), halfExtent_(vol.halfExtent()), vol_(&vol) {}

FastFrames::FastFrames(std::shared_ptr<const Grid> grid, const glm::dvec3& halfExtent)
    : fast_(std::move(grid)), halfExtent_(halfExtent) {}

FrameStats FastFrames::render(const Settings& s, Image& out) {
  FrameStats st = fast_.render(s, Camera::make(s.camera, halfExtent_, s.width, s.height), out);
  st.boundaryCells = fast_.boundaryCells().cellCount;
  return st;
}

MemoryReport FastFrames::memory() const {
  if (vol_) return memoryReport(*vol_, fast_);
  Volume none;
  MemoryReport m = memoryReport(none, fast_);
  m.voxelCount = fast_.grid().voxelCount();
  return m;
}

ReferenceFrames::ReferenceFrames(const Volume& vol, const TransferFunction& tf)
    : vol_(vol), ref_(vol), tf_(tf), halfExtent_(vol.halfExtent()) {}

MemoryReport ReferenceFrames::memory() const {
  MemoryReport m;
  m.voxelCount = vol_.voxelCount();
  m.entries = {{"volume (as read)", vol_.byteCount()}, {"reference values (double)", vol_.voxelCount() * sizeof(double)}};
  return m;
}

FrameStats ReferenceFrames::render(const Settings& s, Image& out) {
  return ref_.render(s, Camera::make(s.camera, halfExtent_, s.width, s.height), tf_, out);
}

}  // namespace tcvol
