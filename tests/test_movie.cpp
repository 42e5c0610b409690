// Movies of a camera path (view/movie.h, `tcvol movie`, the viewer's `movie` event): one
// frame a path frame, each the renderer's image at that camera; MP4 through ffmpeg's
// libraries (io/video_writer.h) decodes back; a taken or unwritable output is a one-line
// error and nothing the user had changes; a cancelled movie leaves nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/video_writer.h"
#include "renderer/image.h"
#include "tests/test_util.h"
#include "tests/viewer_run.h"
#include "view/movie.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

// Three cameras unlike each other (turned, rolled, zoomed, panned).
const char* const kPath = "10 5 0 1 0 0\n40 -10 15 1.3 4 -3\n# a comment\n80 20 -5 0.8 0 0\n";
const char* const kCameras[] = {"--azimuth 10 --elevation 5 --roll 0 --zoom 1 --pan-x 0 --pan-y 0",
                                "--azimuth 40 --elevation -10 --roll 15 --zoom 1.3 --pan-x 4 --pan-y -3",
                                "--azimuth 80 --elevation 20 --roll -5 --zoom 0.8 --pan-x 0 --pan-y 0"};

using test::freshDir;

int lines(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return static_cast<int>(std::count(t.begin(), t.end(), '\n')) + 1;
}

TEST(Movie, EveryFrameIsTheRenderersImageAtThePathsCamera) {
  const fs::path dir = freshDir("movie-cli");
  std::ofstream(dir / "three.path") << kPath;
  const fs::path out = dir / "frames";
  const test::CliRun r = test::runTcvol("movie -v builtin:efield --size 64x48 --shading --path '" + (dir / "three.path").string() +
                                        "' --out '" + out.string() + "'");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("wrote 3 frames (64x48)"), std::string::npos) << r.out;
  int count = 0;
  for (auto& e : fs::directory_iterator(out)) count += e.is_regular_file();
  ASSERT_EQ(count, 3);
  for (int k = 0; k < 3; ++k) {
    const fs::path ref = dir / ("ref-" + std::to_string(k) + ".png");
    const test::CliRun rr = test::runTcvol("render -v builtin:efield --size 64x48 --shading " + std::string(kCameras[k]) +
                                           " --out '" + ref.string() + "'");
    ASSERT_EQ(rr.rc, 0) << rr.out;
    EXPECT_TRUE(test::identical(readPng((out / movieFrameName(k, 3)).string()), readPng(ref.string()))) << "frame " << k;
  }
}

TEST(Movie, ATakenOrUnwritableOutputIsAOneLineErrorAndNothingChanges) {
  const fs::path dir = freshDir("movie-bad");
  std::ofstream(dir / "three.path") << kPath;
  const std::string path = " --path '" + (dir / "three.path").string() + "'";
  // A folder that exists (with someone's file in it).
  fs::create_directories(dir / "taken");
  std::ofstream(dir / "taken" / "frame-00001.png") << "mine";
  test::CliRun r = test::runTcvol("movie -v builtin:efield --size 32x24" + path + " --out '" + (dir / "taken").string() + "'");
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("exists"), std::string::npos) << r.out;
  EXPECT_EQ(test::readText(dir / "taken" / "frame-00001.png"), "mine");
  // A folder whose parent does not exist.
  r = test::runTcvol("movie -v builtin:efield --size 32x24" + path + " --out '" + (dir / "no" / "such").string() + "'");
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_FALSE(fs::exists(dir / "no"));
  // An MP4 that exists.
  std::ofstream(dir / "taken.mp4") << "mine";
  r = test::runTcvol("movie -v builtin:efield --size 32x24" + path + " --out '" + (dir / "taken.mp4").string() + "'");
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_EQ(test::readText(dir / "taken.mp4"), "mine");
  // A path that does not parse.
  std::ofstream(dir / "bad.path") << "10 5 0 1 0\n";
  r = test::runTcvol("movie -v builtin:efield --size 32x24 --path '" + (dir / "bad.path").string() + "' --out '" + (dir / "x").string() + "'");
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST(Movie, ACancelledMovieLeavesNothing) {
  const fs::path dir = freshDir("movie-cancel");
  CameraPath path;
  path.frames.resize(5);
  Settings base;
  base.width = 8;
  base.height = 6;
  for (const std::string name : {"frames", "movie.mp4"}) {
    if (name == "movie.mp4" && !videoSupported()) continue;
    MovieProgress progress;
    int rendered = 0;
    // The "user" cancels while frame 2 renders; the movie stops before frame 3.
    const std::string msg = writeMovie(movieFrames(path, base), [&](const Settings& s, Image& img) {
      img = Image(s.width, s.height);
      if (++rendered == 2) progress.cancel = true;
    }, (dir / name).string(), kMovieFps, &progress);
    EXPECT_NE(msg.find("cancelled"), std::string::npos) << msg;
    EXPECT_EQ(rendered, 2);
    EXPECT_TRUE(progress.finished);
    EXPECT_EQ(progress.done, 2);
    EXPECT_EQ(progress.total, 5);
    EXPECT_TRUE(fs::is_empty(dir)) << name;
  }
}

TEST(Movie, AnMp4DecodesWithEveryFrameAtItsSize) {
  if (!videoSupported()) GTEST_SKIP() << "built without ffmpeg's libraries";
  const fs::path dir = freshDir("movie-mp4");
  const fs::path mp4 = dir / "orbit.mp4";
  // 18 frames of the shipped orbit at an odd size (padded to even by one black column/row).
  std::ostringstream path;
  const CameraPath orbit = CameraPath::fromSpec("orbit");
  for (int i = 0; i < 18; ++i) path << orbit.frames[i].azimuth << " " << orbit.frames[i].elevation << " 0 1 0 0\n";
  std::ofstream(dir / "short.path") << path.str();
  const test::CliRun r = test::runTcvol("movie -v builtin:efield --size 65x47 --path '" + (dir / "short.path").string() +
                                        "' --out '" + mp4.string() + "'");
  ASSERT_EQ(r.rc, 0) << r.out;
  const VideoInfo v = probeVideo(mp4.string());
  EXPECT_EQ(v.frames, 18);
  EXPECT_EQ(v.width, 66);
  EXPECT_EQ(v.height, 48);
  // Only the movie is left: no temporary beside it.
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".mp4";
  EXPECT_EQ(files, 1);
}

#ifdef TCVOL_HAVE_UI

TEST(ViewerMovie, TheViewersMovieFramesAreTheRenderersImages) {
  const fs::path dir = freshDir("viewer-movie");
  const fs::path pathFile = dir / "three.path", out = dir / "frames";
  std::ofstream(pathFile) << kPath;
  const test::ViewRun r = test::runView("view-movie", "3 movie \"" + pathFile.string() + "\" \"" + out.string() + "\"\n6 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.state["message"].get<std::string>().find("wrote 3 frames"), std::string::npos) << r.state["message"];
  const int w = r.state["settings"]["width"], h = r.state["settings"]["height"];
  const std::string window = std::to_string(r.state["value_window"][0].get<double>()) + "," +
                             std::to_string(r.state["value_window"][1].get<double>());
  for (int k = 0; k < 3; ++k) {
    const fs::path ref = dir / ("ref-" + std::to_string(k) + ".png");
    const test::CliRun rr = test::runTcvol("render -v builtin:efield --size " + std::to_string(w) + "x" + std::to_string(h) +
                                           " --shading --window " + window + " " + kCameras[k] + " --out '" + ref.string() + "'");
    ASSERT_EQ(rr.rc, 0) << rr.out;
    EXPECT_TRUE(test::identical(readPng((out / movieFrameName(k, 3)).string()), readPng(ref.string()))) << "frame " << k;
  }
  // The shown frame was left alone: nothing was rendered for the view after the movie.
  for (const auto& e : r.state["frame_log"]) EXPECT_LT(e["ui_frame"].get<int>(), 3);
}

TEST(ViewerMovie, ATakenOutputIsAMessageAndTheFolderIsKept) {
  const fs::path dir = freshDir("viewer-movie-taken");
  std::ofstream(dir / "three.path") << kPath;
  fs::create_directories(dir / "taken");
  const test::ViewRun r = test::runView("view-movie-taken", "3 movie \"" + (dir / "three.path").string() + "\" \"" +
                                                                 (dir / "taken").string() + "\"\n6 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.state["message"].get<std::string>().find("exists"), std::string::npos) << r.state["message"];
  EXPECT_TRUE(fs::is_empty(dir / "taken"));
}

#endif

}  // namespace
}  // namespace tcvol

// ffmpeg's libraries are a loadable module (docs/architecture.md, "Loadable modules"): a
// command that writes no movie never loads them; one that writes an MP4 loads the module.
TEST(VideoModule, FfmpegIsLoadedOnlyByAMovieThatNeedsIt) {
  const test::CliRun version = test::runTcvol("render -v builtin:efield --size 16x16 --out '" +
                                              (freshDir("video-module-none") / "x.png").string() + "'", "LD_DEBUG=files");
  ASSERT_EQ(version.rc, 0) << version.out;
  EXPECT_NE(version.out.find("libstdc++"), std::string::npos) << "LD_DEBUG printed nothing:\n" << version.out;
  EXPECT_EQ(version.out.find("libavformat"), std::string::npos) << version.out;
  EXPECT_EQ(version.out.find("libtcvol_video"), std::string::npos) << version.out;
  if (!videoSupported()) GTEST_SKIP() << "built without ffmpeg's libraries";
  const fs::path dir = freshDir("video-module");
  std::ofstream(dir / "one.path") << "0 0 0 1 0 0\n";
  const test::CliRun movie = test::runTcvol("movie -v builtin:efield --size 16x16 --path '" + (dir / "one.path").string() +
                                            "' --out '" + (dir / "one.mp4").string() + "'", "LD_DEBUG=files");
  ASSERT_EQ(movie.rc, 0) << movie.out;
  EXPECT_NE(movie.out.find("libtcvol_video"), std::string::npos) << movie.out;
  EXPECT_NE(movie.out.find("libavformat"), std::string::npos) << movie.out;
}
