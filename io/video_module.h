#pragma once
// The interface between tcvol and its video module (io/video_module.cpp, built as the
// loadable library libtcvol_video.so when ffmpeg's libraries are found). ffmpeg's libraries
// pull in about 130 shared libraries of codecs, networking and fonts; linked into tcvol they
// were loaded and relocated at every start of every command (about half its start-up time)
// although only `tcvol movie ... FILE.mp4` uses them. io/video_writer.cpp loads the module the
// first time a movie is written or read back. docs/architecture.md, "Loadable modules".
//
// The module is built from this tree by the same compiler in the same build, so it shares
// tcvol's C++ ABI: its functions throw tcvol::Error with a one-line message.
#include <cstdint>
#include <string>

namespace tcvol::video {

// An open MP4 file being written: RGB24 frames of the even size given at open.
class Encoder {
 public:
  virtual ~Encoder() = default;
  virtual void add(const std::uint8_t* rgb) = 0;  // evenWidth * evenHeight * 3 bytes
  virtual void finish() = 0;                      // flushes, writes the trailer, closes
  virtual const char* codec() const = 0;
};

struct Probe {
  int width = 0, height = 0, frames = 0;
  std::string codec;
};

struct Module {
  int version;  // kVersion of the module's build
  // Opens `tmp` (an existing empty file the caller made exclusively) as an MP4 of the given
  // even size; `label` names the file in messages.
  Encoder* (*openEncoder)(const std::string& tmp, const std::string& label, int evenWidth, int evenHeight, int fps);
  // Decodes every frame of a video file.
  Probe (*probe)(const std::string& path);
};

constexpr int kVersion = 1;

}  // namespace tcvol::video

// The module's one exported symbol.
extern "C" const tcvol::video::Module* tcvol_video_module();
