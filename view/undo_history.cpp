#include "view/undo_history.h"

#include <algorithm>

namespace tcvol {

namespace {
bool samePose(const TrackerPose& a, const TrackerPose& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.yaw == b.yaw && a.pitch == b.pitch && a.roll == b.roll;
}
}  // namespace

bool sameUndoState(const UndoState& a, const UndoState& b) {
  return a.camera == b.camera && samePose(a.pose, b.pose) &&
         std::equal(a.tf.begin(), a.tf.end(), b.tf.begin(), b.tf.end(), [](const TfPoint& p, const TfPoint& q) {
           return p.v == q.v && p.r == q.r && p.g == q.g && p.b == q.b && p.a == q.a;
         });
}

void UndoHistory::record(const UndoState& s) {
  if (!states_.empty() && sameUndoState(states_[current_], s)) return;
  if (!states_.empty()) states_.erase(states_.begin() + static_cast<std::ptrdiff_t>(current_) + 1, states_.end());
  states_.push_back(s);
  if (states_.size() > capacity_) states_.erase(states_.begin());
  current_ = states_.size() - 1;
}

std::optional<UndoState> UndoHistory::undo() {
  if (states_.empty() || current_ == 0) return std::nullopt;
  return states_[--current_];
}

std::optional<UndoState> UndoHistory::redo() {
  if (states_.empty() || current_ + 1 >= states_.size()) return std::nullopt;
  return states_[++current_];
}

}  // namespace tcvol
