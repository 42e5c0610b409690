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
  // A fixed level is a deterministic output: it waits for that level (with a budget,
  // frames come from whatever is ready).
  if (s.level >= 0 && s.level < session_.hierarchy().levelCount()) session_.waitReady(s.level);
  return session_.renderer().render(f, out);
}

}  // namespace tcvol
