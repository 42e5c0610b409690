// tcvol movie: every frame of a camera path at full quality, to a new folder of numbered
// PNGs or (built with ffmpeg's libraries) an MP4 file. view/movie.h; docs/viewer.md, "Movies".
#include <cstdio>
#include <memory>

#include <unistd.h>

#include "app/commands.h"
#include "io/camera_path.h"
#include "io/video_writer.h"
#include "renderer/frame_renderer.h"
#include "renderer/image.h"
#include "view/movie.h"
#include "view/scene.h"

namespace tcvol {

namespace {

int runMovie(const SceneOptions& opt, const Settings& s, const std::string& pathSpec, const std::string& out, int fps) {
  if (s.level != 0 || s.budgetMs > 0) throw Error("movie: frames are rendered at full quality; --level and --budget do not apply");
  checkMovieOutput(out);  // before the work, not after it
  const CameraPath path = CameraPath::fromSpec(pathSpec);
  if (path.frames.empty()) throw Error("movie: the camera path '" + pathSpec + "' has no frames");
  Scene scene = loadScene(opt);
  // The renderer `tcvol render` uses at level 0 without a budget, so a frame is its image.
  std::unique_ptr<FrameRenderer> renderer;
  if (s.mode == RenderMode::Reference) renderer = std::make_unique<ReferenceFrames>(scene.volume, scene.tf);
  else renderer = std::make_unique<FastFrames>(scene.volume, scene.tf);
  const bool tty = ::isatty(2) == 1;
  const std::vector<Settings> frames = movieFrames(path, s);
  int i = 0;
  const std::string msg = writeMovie(frames, [&](const Settings& f, Image& img) {
    if (tty) std::fprintf(stderr, "\rframe %d / %zu", ++i, frames.size());
    renderComposed(*renderer, f, img);
  }, out, fps);
  if (tty) std::fprintf(stderr, "\n");
  std::printf("%s\n", msg.c_str());
  return 0;
}

}  // namespace

Command addMovieCommand(CLI::App& app) {
  struct State {
    SceneOptions scene;
    Settings settings;
    std::string size, mode, path, out;
    int fps = kMovieFps;
  };
  auto st = std::make_shared<State>();
  auto* movie = app.add_subcommand("movie", "render every frame of a camera path to a PNG folder or an MP4 file");
  addSceneOptions(*movie, st->scene, true);
  addSettingsOptions(*movie, st->settings, st->size, st->mode);
  movie->add_option("--path", st->path, "camera path file (docs/viewer.md) or a name in assets/paths (orbit, flyby, sixdof); its cameras replace --azimuth .. --pan-y")->required();
  movie->add_option("--out", st->out,
                    videoBuilt() ? "a new folder for frame-NNNNN.png, or FILE.mp4" : "a new folder for frame-NNNNN.png (this build has no MP4)")
      ->required();
  movie->add_option("--fps", st->fps, "frames per second of an MP4")->check(CLI::Range(1, 240))->default_val(kMovieFps);
  return {movie, [st] {
            applySettingsText(st->settings, st->size, st->mode);
            return runMovie(st->scene, st->settings, st->path, st->out, st->fps);
          }};
}

}  // namespace tcvol
