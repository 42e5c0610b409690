#include "lod/lod_frames.h"

namespace tcvol {

FrameStats LodFrames::render(const Settings& s, Image& out) {
  if (!started_) {
    t0_ = Clock::now();
    started_ = true;
  }
  if (s.budgetMs > 0) return session_.frame(msSince(t0_), s, true, out).stats;
  LodFrame f;
  f.settings = s;
  return session_.renderer().render(f, out);
}

}  // namespace tcvol
