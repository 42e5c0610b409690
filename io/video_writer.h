#pragma once
// MP4 movies (H.264, or MPEG-4 part 2 where libavcodec has no H.264 encoder) through ffmpeg's
// libraries (libavformat, libavcodec, libswscale), when tcvol is built with them
// (TCVOL_HAVE_FFMPEG; io/CMakeLists.txt finds them). docs/viewer.md, "Movies".
//
// The file is written to a temporary in the target's folder and moved into place by
// commit() only if no file of that name exists by then: nothing the user had is replaced.
// An encoder needs even sizes (YUV 4:2:0): an odd width or height gets one black column or
// row at the right or the bottom.
#include <memory>
#include <string>

namespace tcvol {

struct Image;

// Whether this build can write (and read back) MP4 files: loads the video module
// (io/video_module.h) if it is not loaded yet.
bool videoSupported();
// Whether this build has the video module at all, without loading it (help texts, labels).
bool videoBuilt();

class VideoWriter {
 public:
  // Throws Error (one line) when the build has no ffmpeg, the size is absurd, the target
  // exists or its folder cannot be written.
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();  // removes the temporary unless commit() succeeded
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void add(const Image& frame);  // the size given to the constructor; throws Error
  void commit();                 // flushes the encoder, closes, moves into place
  const std::string& codecName() const { return codec_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_, codec_;
};

struct VideoInfo {
  int width = 0, height = 0;
  int frames = 0;  // decoded, every one
  std::string codec;
};
// Decodes every frame of a video file (tests; `tcvol movie` prints it); throws Error.
VideoInfo probeVideo(const std::string& path);

// Moves the file `from` to `to` unless `to` exists (link + unlink: atomic, never replaces);
// throws Error with the reason.
void renameNoReplace(const std::string& from, const std::string& to);

}  // namespace tcvol
