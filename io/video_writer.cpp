#include "io/video_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include "io/video_module.h"
#include "renderer/atomic_file.h"
#include "renderer/error.h"
#include "renderer/image.h"

namespace tcvol {

void renameNoReplace(const std::string& from, const std::string& to) {
  if (::link(from.c_str(), to.c_str()) != 0)
    throw Error("cannot write '" + to + "': " + (errno == EEXIST ? std::string("a file of that name exists") : std::strerror(errno)));
  ::unlink(from.c_str());
}

namespace {

// The video module (io/video_module.h), loaded once, at the first movie that needs it.
struct LoadedModule {
  const video::Module* module = nullptr;
  std::string error;  // why there is none
};

const LoadedModule& videoModule() {
  static const LoadedModule loaded = [] {
    LoadedModule r;
#ifndef TCVOL_HAVE_FFMPEG
    r.error = "this tcvol was built without ffmpeg's libraries (libavcodec-dev, libavformat-dev, libswscale-dev)";
#else
    const char* path = TCVOL_VIDEO_MODULE;
    void* lib = ::dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      const char* why = ::dlerror();
      r.error = std::string("the video module cannot be loaded: ") + (why ? why : path);
      return r;
    }
    using Entry = const video::Module* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(lib, "tcvol_video_module"));
    const video::Module* m = entry ? entry() : nullptr;
    if (!m || m->version != video::kVersion) {
      r.error = std::string("the video module '") + path + "' belongs to another build of tcvol";
      return r;
    }
    r.module = m;
#endif
    return r;
  }();
  return loaded;
}

// Calls into the module with its errors as this binary's Error (one line, the same type
// whatever the module's copy of the class).
template <class F>
auto moduleCall(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
}

}  // namespace

bool videoSupported() { return videoModule().module != nullptr; }

bool videoBuilt() {
#ifdef TCVOL_HAVE_FFMPEG
  return true;
#else
  return false;
#endif
}

struct VideoWriter::Impl {
  std::string tmp;
  std::unique_ptr<video::Encoder> encoder;
  int width = 0, height = 0;          // of the images given
  int evenWidth = 0, evenHeight = 0;  // of the movie (YUV 4:2:0 needs even sizes)
  std::vector<std::uint8_t> rgb;      // one image as RGB24 at the even size
  bool committed = false;

  ~Impl() {
    encoder.reset();  // closes the file before it is removed
    if (!committed && !tmp.empty()) ::unlink(tmp.c_str());
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps) : impl_(std::make_unique<Impl>()), path_(path) {
  const LoadedModule& loaded = videoModule();
  if (!loaded.module) throw Error("cannot write '" + path + "': " + loaded.error + "; write a PNG folder instead");
  if (width < 1 || height < 1 || width > 16384 || height > 16384) throw Error("cannot write '" + path + "': the size must lie in 1..16384");
  if (fps < 1 || fps > 240) throw Error("cannot write '" + path + "': the frame rate must lie in 1..240");
  checkWritable(path);
  if (std::filesystem::exists(std::filesystem::symlink_status(path)))
    throw Error("cannot write '" + path + "': a file of that name exists");
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
  m.evenWidth = (width + 1) & ~1;
  m.evenHeight = (height + 1) & ~1;
  // A unique temporary beside the target (created exclusively, then opened by libavformat).
  for (int i = 0;; ++i) {
    m.tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(i) + ".mp4";
    const int fd = ::open(m.tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      break;
    }
    if (errno != EEXIST || i > 100) {
      const int err = errno;
      m.tmp.clear();
      throw Error("cannot write '" + path + "': " + std::strerror(err));
    }
  }
  m.encoder.reset(moduleCall([&] { return loaded.module->openEncoder(m.tmp, path, m.evenWidth, m.evenHeight, fps); }));
  codec_ = m.encoder->codec();
  m.rgb.assign(static_cast<std::size_t>(m.evenWidth) * m.evenHeight * 3, 0);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::add(const Image& img) {
  Impl& m = *impl_;
  if (img.width != m.width || img.height != m.height)
    throw Error("cannot write '" + path_ + "': a frame of " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                " in a movie of " + std::to_string(m.width) + "x" + std::to_string(m.height));
  const int w = m.evenWidth;
  for (int y = 0; y < img.height; ++y)  // like writePng: round(255 clamp(C))
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.pixel(x, y);
      std::uint8_t* q = &m.rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      for (int c = 0; c < 3; ++c) q[c] = static_cast<std::uint8_t>(std::lround(255.f * std::clamp(p[c], 0.f, 1.f)));
    }
  moduleCall([&] { m.encoder->add(m.rgb.data()); });
}

void VideoWriter::commit() {
  Impl& m = *impl_;
  moduleCall([&] { m.encoder->finish(); });
  renameNoReplace(m.tmp, path_);
  m.committed = true;
}

VideoInfo probeVideo(const std::string& path) {
  const LoadedModule& loaded = videoModule();
  if (!loaded.module) throw Error("cannot read '" + path + "': " + loaded.error);
  const video::Probe p = moduleCall([&] { return loaded.module->probe(path); });
  VideoInfo info;
  info.width = p.width;
  info.height = p.height;
  info.frames = p.frames;
  info.codec = p.codec;
  return info;
}

}  // namespace tcvol
