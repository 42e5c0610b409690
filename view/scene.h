#pragma once
// A loaded scene: the volume (with its window applied) and the transfer function.
#include <string>

#include "view/options.h"
#include "renderer/transfer_function.h"
#include "renderer/volume.h"

namespace tcvol {

struct Scene {
  std::string volumeSpec, tfSpec;
  Volume volume;
  TransferFunction tf;
};

Scene loadScene(const SceneOptions& opt);
// The window options of `opt` on `vol` (loadScene): --window, else the data's range
// [dataMin, dataMax] when opt.dataWindow (the whole volume's, for a part read by a rank).
void applyWindowOptions(Volume& vol, const SceneOptions& opt, double dataMin, double dataMax);
// Writes through a temporary file renamed into place, so a failure never leaves a partial
// file nor destroys the one that was there.
void writeImageAtomically(const struct Image& img, const std::string& path, bool pfm);

}  // namespace tcvol
