#pragma once
// Level-of-detail frames through the renderer interface (renderer/frame_renderer.h): with a
// budget (Settings.budgetMs > 0) the session's controller plans each frame, the camera
// counting as moving; without one, Settings.level is rendered whole (waiting for it when the
// session prepares in the background).
#include "lod/lod_memory_report.h"
#include "lod/lod_session.h"
#include "renderer/clock.h"
#include "renderer/frame_renderer.h"

namespace tcvol {

class LodFrames final : public FrameRenderer {
 public:
  explicit LodFrames(LodSession& session) : session_(session) {}
  // Throws Error for a level the hierarchy does not have or the reference mode.
  FrameStats render(const Settings& s, Image& out) override;
  MemoryReport memory() const override { return memoryReport(session_.volume(), session_.renderer()); }

 private:
  LodSession& session_;
  bool started_ = false;
  Clock::time_point t0_;  // the controller's clock starts at the first frame
};

}  // namespace tcvol
