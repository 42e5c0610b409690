#include "renderer/frame_renderer.h"

#include "renderer/camera.h"
#include "renderer/grid.h"

namespace tcvol {

FastFrames::FastFrames(const Volume& vol, const TransferFunction& tf)
    : fast_(std::make_shared<Grid>(normalisedGrid(vol))), halfExtent_(vol.halfExtent()) {
  fast_.setTransferFunction(tf);
}

FastFrames::FastFrames(std::shared_ptr<const Grid> grid, const glm::dvec3& halfExtent)
    : fast_(std::move(grid)), halfExtent_(halfExtent) {}

FrameStats FastFrames::render(const Settings& s, Image& out) {
  FrameStats st = fast_.render(s, Camera::make(s.camera, halfExtent_, s.width, s.height), out);
  st.boundaryCells = fast_.boundaryCells().cellCount;
  return st;
}

ReferenceFrames::ReferenceFrames(const Volume& vol, const TransferFunction& tf)
    : ref_(vol), tf_(tf), halfExtent_(vol.halfExtent()) {}

FrameStats ReferenceFrames::render(const Settings& s, Image& out) {
  return ref_.render(s, Camera::make(s.camera, halfExtent_, s.width, s.height), tf_, out);
}

}  // namespace tcvol
