#pragma once
// Undo and redo of what the user edits by hand in the viewer: the camera (the mouse-driven
// base camera and the tracker pose) and the transfer function's points. The UI records a
// state whenever it differs from the last one recorded and no control is held, so one drag
// or one slider move is one step (docs/viewer.md, "Undo").
#include <cstddef>
#include <optional>
#include <vector>

#include "renderer/camera.h"
#include "renderer/transfer_function.h"
#include "view/tracker.h"

namespace tcvol {

struct UndoState {
  CameraParams camera;
  TrackerPose pose;
  std::vector<TfPoint> tf;
};
bool sameUndoState(const UndoState& a, const UndoState& b);

class UndoHistory {
 public:
  explicit UndoHistory(std::size_t capacity = 200) : capacity_(capacity) {}
  // A new state: kept when it differs from the current one (the redo steps are dropped).
  void record(const UndoState& s);
  // The state before / after the current one (which it becomes); none at either end.
  std::optional<UndoState> undo();
  std::optional<UndoState> redo();
  std::size_t size() const { return states_.size(); }

 private:
  std::size_t capacity_;
  std::vector<UndoState> states_;
  std::size_t current_ = 0;  // index into states_ (valid when not empty)
};

}  // namespace tcvol
