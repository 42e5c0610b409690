#include "view/movie.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <unistd.h>

#include "io/video_writer.h"
#include "renderer/atomic_file.h"
#include "renderer/error.h"
#include "renderer/frame_renderer.h"
#include "renderer/image.h"
#include "view/render_worker.h"

namespace tcvol {

namespace fs = std::filesystem;

bool isMp4Name(const std::string& out) {
  if (out.size() < 4) return false;
  std::string ext = out.substr(out.size() - 4);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".mp4";
}

void checkMovieOutput(const std::string& out) {
  if (out.empty()) throw Error("movie: no output named (a new folder, or FILE.mp4)");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(out, ec)))
    throw Error("movie: '" + out + "' exists; a movie goes to a new " + (isMp4Name(out) ? "file" : "folder"));
  if (isMp4Name(out)) {
    if (!videoSupported())
      throw Error("movie: '" + out + "': this tcvol was built without ffmpeg's libraries (libavcodec-dev, libavformat-dev, libswscale-dev); name a folder for PNG frames instead");
    checkWritable(out);
    return;
  }
  fs::path parent = fs::path(out).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) throw Error("movie: cannot create '" + out + "': its folder '" + parent.string() + "' does not exist");
  if (::access(parent.c_str(), W_OK | X_OK) != 0) throw Error("movie: cannot create '" + out + "': '" + parent.string() + "' is not writable");
}

std::string movieFrameName(int i, int n) {
  const std::size_t digits = std::max<std::size_t>(5, std::to_string(n).size());
  std::string num = std::to_string(i + 1);
  if (num.size() < digits) num.insert(0, digits - num.size(), '0');
  return "frame-" + num + ".png";
}

std::vector<Settings> movieFrames(const CameraPath& path, const Settings& base, double panScale) {
  std::vector<Settings> v;
  v.reserve(path.frames.size());
  for (const CameraParams& c : path.frames) {
    Settings s = base;
    s.camera = c;
    s.camera.panX *= panScale;
    s.camera.panY *= panScale;
    v.push_back(s);
  }
  return v;
}

void renderComposed(FrameRenderer& r, const Settings& s, Image& out) {
  const std::vector<Settings> views = ui::eyeViews(s);
  if (views.size() != 2) {
    r.render(views[0], out);
    return;
  }
  Image eyes[2];
  for (int e = 0; e < 2; ++e) r.render(views[e], eyes[e]);
  out = s.stereo == StereoMode::Anaglyph ? anaglyph(eyes[0], eyes[1]) : sideBySide(eyes[0], eyes[1]);
}

namespace {

// A PNG folder being written: removed with what it holds unless kept.
struct FolderOutput {
  fs::path dir;
  std::vector<fs::path> written;
  bool keep = false;
  ~FolderOutput() {
    if (keep) return;
    std::error_code ec;
    for (auto& f : written) fs::remove(f, ec);
    fs::remove(dir, ec);  // only if empty: nothing of anyone else's goes
  }
};

}  // namespace

std::string writeMovie(const std::vector<Settings>& frames, const MovieRender& render, const std::string& out, int fps,
                       MovieProgress* progress) {
  std::string msg;
  try {
    checkMovieOutput(out);
    if (frames.empty()) throw Error("movie: the camera path has no frames");
    const int n = static_cast<int>(frames.size());
    if (progress) progress->total = n;
    std::unique_ptr<VideoWriter> video;
    std::optional<FolderOutput> folder;
    if (!isMp4Name(out)) {
      std::error_code ec;
      if (!fs::create_directory(out, ec)) throw Error("movie: cannot create '" + out + "': " + (ec ? ec.message() : "it exists"));
      folder.emplace();
      folder->dir = out;
    }
    Image img;
    int width = 0, height = 0;
    for (int i = 0; i < n; ++i) {
      if (progress && progress->cancel) {
        msg = "movie cancelled after " + std::to_string(i) + " of " + std::to_string(n) + " frames; nothing written";
        break;
      }
      render(frames[i], img);
      if (i == 0) {
        width = img.width;
        height = img.height;
        if (!folder) video = std::make_unique<VideoWriter>(out, width, height, fps);
      }
      if (folder) {
        const fs::path f = folder->dir / movieFrameName(i, n);
        folder->written.push_back(f);  // removed on failure, even a partial write (none: atomic)
        writePng(img, f.string());
      } else {
        video->add(img);
      }
      if (progress) progress->done = i + 1;
    }
    if (msg.empty()) {
      if (video) video->commit();
      if (folder) folder->keep = true;
      msg = "wrote " + std::to_string(n) + " frames (" + std::to_string(width) + "x" + std::to_string(height) + ") to " + out +
            (video ? " (" + video->codecName() + ")" : "");
    }
  } catch (const std::exception& e) {
    if (progress) progress->finish(e.what());
    throw;
  }
  if (progress) progress->finish(msg);
  return msg;
}

}  // namespace tcvol
