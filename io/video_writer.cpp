#include "io/video_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "renderer/atomic_file.h"
#include "renderer/error.h"
#include "renderer/image.h"

#ifdef TCVOL_HAVE_FFMPEG
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}
#endif

namespace tcvol {

void renameNoReplace(const std::string& from, const std::string& to) {
  if (::link(from.c_str(), to.c_str()) != 0)
    throw Error("cannot write '" + to + "': " + (errno == EEXIST ? std::string("a file of that name exists") : std::strerror(errno)));
  ::unlink(from.c_str());
}

#ifndef TCVOL_HAVE_FFMPEG

bool videoSupported() { return false; }
struct VideoWriter::Impl {};
VideoWriter::VideoWriter(const std::string& path, int, int, int) : path_(path) {
  throw Error("cannot write '" + path + "': this tcvol was built without ffmpeg's libraries (libavcodec-dev, libavformat-dev, libswscale-dev); write a PNG folder instead");
}
VideoWriter::~VideoWriter() = default;
void VideoWriter::add(const Image&) {}
void VideoWriter::commit() {}
VideoInfo probeVideo(const std::string& path) { throw Error("cannot read '" + path + "': this tcvol was built without ffmpeg's libraries"); }

#else

namespace {

std::string avError(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

// The libraries log to stderr (libx264 a dozen lines of statistics a movie): errors only.
void quietLogs() { av_log_set_level(AV_LOG_ERROR); }

}  // namespace

bool videoSupported() { return true; }

struct VideoWriter::Impl {
  std::string tmp;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int width = 0, height = 0;      // of the images given
  std::vector<std::uint8_t> rgb;  // one image as RGB24 at the even size
  std::int64_t pts = 0;
  bool opened = false, committed = false;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (opened) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
    if (!committed && !tmp.empty()) ::unlink(tmp.c_str());
  }

  void check(int err, const std::string& what) {
    if (err < 0) throw Error("cannot write '" + tmp + "': " + what + ": " + avError(err));
  }

  // Sends `f` (null: flush) and writes every packet the encoder has ready.
  void encode(AVFrame* f) {
    check(avcodec_send_frame(enc, f), "encoding");
    for (;;) {
      const int r = avcodec_receive_packet(enc, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "encoding");
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(fmt, packet), "writing");
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps) : impl_(std::make_unique<Impl>()), path_(path) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) throw Error("cannot write '" + path + "': the size must lie in 1..16384");
  if (fps < 1 || fps > 240) throw Error("cannot write '" + path + "': the frame rate must lie in 1..240");
  checkWritable(path);
  quietLogs();
  if (std::filesystem::exists(std::filesystem::symlink_status(path)))
    throw Error("cannot write '" + path + "': a file of that name exists");
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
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
  m.check(avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.tmp.c_str()), "the MP4 muxer");
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (!codec) throw Error("cannot write '" + path + "': libavcodec has neither an H.264 nor an MPEG-4 encoder");
  codec_ = codec->name;
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.enc = avcodec_alloc_context3(codec);
  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (!m.stream || !m.enc || !m.frame || !m.packet) throw Error("cannot write '" + path + "': out of memory");
  m.enc->width = (width + 1) & ~1;
  m.enc->height = (height + 1) & ~1;
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  m.enc->time_base = AVRational{1, fps};
  m.enc->framerate = AVRational{fps, 1};
  m.enc->gop_size = fps;
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (codec_ == "libx264") {
    av_opt_set(m.enc->priv_data, "crf", "18", 0);  // visually lossless
    av_opt_set(m.enc->priv_data, "preset", "medium", 0);
  } else {
    m.enc->flags |= AV_CODEC_FLAG_QSCALE;
    m.enc->global_quality = FF_QP2LAMBDA * 2;
  }
  m.check(avcodec_open2(m.enc, codec, nullptr), "opening the encoder");
  m.check(avcodec_parameters_from_context(m.stream->codecpar, m.enc), "the stream");
  m.stream->time_base = m.enc->time_base;
  m.check(avio_open(&m.fmt->pb, m.tmp.c_str(), AVIO_FLAG_WRITE), "opening");
  m.opened = true;
  m.check(avformat_write_header(m.fmt, nullptr), "the header");
  m.frame->format = m.enc->pix_fmt;
  m.frame->width = m.enc->width;
  m.frame->height = m.enc->height;
  m.check(av_frame_get_buffer(m.frame, 0), "a frame");
  m.sws = sws_getContext(m.enc->width, m.enc->height, AV_PIX_FMT_RGB24, m.enc->width, m.enc->height, AV_PIX_FMT_YUV420P,
                         SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (!m.sws) throw Error("cannot write '" + path + "': libswscale cannot convert RGB to YUV 4:2:0");
  m.rgb.assign(static_cast<std::size_t>(m.enc->width) * m.enc->height * 3, 0);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::add(const Image& img) {
  Impl& m = *impl_;
  if (img.width != m.width || img.height != m.height)
    throw Error("cannot write '" + path_ + "': a frame of " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                " in a movie of " + std::to_string(m.width) + "x" + std::to_string(m.height));
  const int w = m.enc->width;
  for (int y = 0; y < img.height; ++y)  // like writePng: round(255 clamp(C))
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.pixel(x, y);
      std::uint8_t* q = &m.rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      for (int c = 0; c < 3; ++c) q[c] = static_cast<std::uint8_t>(std::lround(255.f * std::clamp(p[c], 0.f, 1.f)));
    }
  m.check(av_frame_make_writable(m.frame), "a frame");
  const std::uint8_t* src[1] = {m.rgb.data()};
  const int stride[1] = {3 * w};
  sws_scale(m.sws, src, stride, 0, m.enc->height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.pts++;
  m.encode(m.frame);
}

void VideoWriter::commit() {
  Impl& m = *impl_;
  m.encode(nullptr);
  m.check(av_write_trailer(m.fmt), "the trailer");
  m.check(avio_closep(&m.fmt->pb), "closing");
  m.opened = false;
  renameNoReplace(m.tmp, path_);
  m.committed = true;
}

VideoInfo probeVideo(const std::string& path) {
  quietLogs();
  AVFormatContext* fmt = nullptr;
  auto fail = [&](const std::string& what, int err) {
    throw Error("cannot read video '" + path + "': " + what + (err < 0 ? ": " + avError(err) : std::string()));
  };
  int r = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr);
  if (r < 0) fail("opening", r);
  struct Closer {
    AVFormatContext** f;
    AVCodecContext* d = nullptr;
    AVPacket* p = nullptr;
    AVFrame* fr = nullptr;
    ~Closer() {
      av_frame_free(&fr);
      av_packet_free(&p);
      avcodec_free_context(&d);
      avformat_close_input(f);
    }
  } closer{&fmt};
  if ((r = avformat_find_stream_info(fmt, nullptr)) < 0) fail("its streams", r);
  const AVCodec* codec = nullptr;
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (s < 0 || !codec) fail("no video stream", s);
  closer.d = avcodec_alloc_context3(codec);
  closer.p = av_packet_alloc();
  closer.fr = av_frame_alloc();
  if (!closer.d || !closer.p || !closer.fr) fail("out of memory", 0);
  if ((r = avcodec_parameters_to_context(closer.d, fmt->streams[s]->codecpar)) < 0) fail("its codec", r);
  if ((r = avcodec_open2(closer.d, codec, nullptr)) < 0) fail("opening the decoder", r);
  VideoInfo info;
  info.codec = codec->name;
  info.width = closer.d->width;
  info.height = closer.d->height;
  auto drain = [&] {
    while (avcodec_receive_frame(closer.d, closer.fr) == 0) ++info.frames;
  };
  while (av_read_frame(fmt, closer.p) >= 0) {
    if (closer.p->stream_index == s && (r = avcodec_send_packet(closer.d, closer.p)) < 0) fail("decoding", r);
    av_packet_unref(closer.p);
    drain();
  }
  avcodec_send_packet(closer.d, nullptr);
  drain();
  return info;
}

#endif

}  // namespace tcvol
