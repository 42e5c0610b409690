#pragma once
// A movie of a camera path (io/camera_path.h): every frame rendered offscreen at full quality
// at the size asked for, written as a numbered PNG sequence into a new folder, or as an MP4
// file where tcvol is built with ffmpeg's libraries (io/video_writer.h). Used by
// `tcvol movie`, the viewer's View panel and the events file's `movie` (docs/viewer.md,
// "Movies"). Nothing the user had is overwritten: the folder or file must not exist yet; a
// failed or cancelled movie leaves nothing behind.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "io/camera_path.h"
#include "renderer/settings.h"

namespace tcvol {

struct Image;
class FrameRenderer;

// The frame rate of the viewer's MP4s and `tcvol movie`'s default.
inline constexpr int kMovieFps = 30;

// Watched by another thread (the viewer's UI) while a movie is rendered: frames done of
// the total, a cancel request, and the outcome once finished.
struct MovieProgress {
  std::atomic<int> done{0}, total{0};
  std::atomic<bool> cancel{false}, finished{false};
  std::string message() const {
    std::lock_guard lock(m);
    return text;
  }
  void finish(const std::string& msg) {
    {
      std::lock_guard lock(m);
      text = msg;
    }
    finished = true;
  }

 private:
  mutable std::mutex m;
  std::string text;
};

// The output is an MP4 file when its name ends in .mp4 (any case), else a new folder.
bool isMp4Name(const std::string& out);
// Throws Error (one line) unless the movie can be written to `out` now: an MP4 needs ffmpeg
// and a name not taken in a writable folder; a folder must not exist, its parent must.
void checkMovieOutput(const std::string& out);
// The name of frame i (0-based) of a sequence of n frames: frame-00001.png ...
std::string movieFrameName(int i, int n);

// One Settings a frame: `base` with the path's camera; the pan (pixels of the image the path
// was recorded at) times panScale.
std::vector<Settings> movieFrames(const CameraPath& path, const Settings& base, double panScale = 1);

// The image of one view: one render, or the two eyes of a stereo mode composed
// (view/render_worker.h eyeViews; anaglyph, side by side).
void renderComposed(FrameRenderer& r, const Settings& s, Image& out);

// Renders every frame and writes the movie to `out` (checkMovieOutput first). Returns what
// was written ("wrote 72 frames (480x320) to DIR"); "cancelled" when progress->cancel was
// set (checked before each frame); throws Error. Either way `progress` is finished with the
// message. fps: the MP4's frame rate.
using MovieRender = std::function<void(const Settings&, Image&)>;
std::string writeMovie(const std::vector<Settings>& frames, const MovieRender& render, const std::string& out, int fps,
                       MovieProgress* progress = nullptr);

}  // namespace tcvol
