// The video module (io/video_module.h): MP4 writing and decoding through ffmpeg's libraries,
// built as libtcvol_video.so and loaded by io/video_writer.cpp when a movie needs it.
#include "io/video_module.h"

#include <memory>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "renderer/error.h"

namespace tcvol::video {
namespace {

std::string avError(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

// The libraries log to stderr (libx264 a dozen lines of statistics a movie): errors only.
void quietLogs() { av_log_set_level(AV_LOG_ERROR); }

class Mp4Encoder final : public Encoder {
 public:
  Mp4Encoder(const std::string& tmp, const std::string& label, int width, int height, int fps) : tmp_(tmp), label_(label) {
    quietLogs();
    check(avformat_alloc_output_context2(&fmt_, nullptr, "mp4", tmp.c_str()), "the MP4 muxer");
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (!codec) throw Error("cannot write '" + label + "': libavcodec has neither an H.264 nor an MPEG-4 encoder");
    codec_ = codec->name;
    stream_ = avformat_new_stream(fmt_, nullptr);
    enc_ = avcodec_alloc_context3(codec);
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!stream_ || !enc_ || !frame_ || !packet_) throw Error("cannot write '" + label + "': out of memory");
    enc_->width = width;
    enc_->height = height;
    enc_->pix_fmt = AV_PIX_FMT_YUV420P;
    enc_->time_base = AVRational{1, fps};
    enc_->framerate = AVRational{fps, 1};
    enc_->gop_size = fps;
    if (fmt_->oformat->flags & AVFMT_GLOBALHEADER) enc_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (codec_ == "libx264") {
      av_opt_set(enc_->priv_data, "crf", "18", 0);  // visually lossless
      av_opt_set(enc_->priv_data, "preset", "medium", 0);
    } else {
      enc_->flags |= AV_CODEC_FLAG_QSCALE;
      enc_->global_quality = FF_QP2LAMBDA * 2;
    }
    check(avcodec_open2(enc_, codec, nullptr), "opening the encoder");
    check(avcodec_parameters_from_context(stream_->codecpar, enc_), "the stream");
    stream_->time_base = enc_->time_base;
    check(avio_open(&fmt_->pb, tmp.c_str(), AVIO_FLAG_WRITE), "opening");
    opened_ = true;
    check(avformat_write_header(fmt_, nullptr), "the header");
    frame_->format = enc_->pix_fmt;
    frame_->width = enc_->width;
    frame_->height = enc_->height;
    check(av_frame_get_buffer(frame_, 0), "a frame");
    sws_ = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (!sws_) throw Error("cannot write '" + label + "': libswscale cannot convert RGB to YUV 4:2:0");
  }

  ~Mp4Encoder() override {
    sws_freeContext(sws_);
    av_packet_free(&packet_);
    av_frame_free(&frame_);
    avcodec_free_context(&enc_);
    if (fmt_) {
      if (opened_) avio_closep(&fmt_->pb);
      avformat_free_context(fmt_);
    }
  }

  void add(const std::uint8_t* rgb) override {
    check(av_frame_make_writable(frame_), "a frame");
    const std::uint8_t* src[1] = {rgb};
    const int stride[1] = {3 * enc_->width};
    sws_scale(sws_, src, stride, 0, enc_->height, frame_->data, frame_->linesize);
    frame_->pts = pts_++;
    encode(frame_);
  }

  void finish() override {
    encode(nullptr);
    check(av_write_trailer(fmt_), "the trailer");
    check(avio_closep(&fmt_->pb), "closing");
    opened_ = false;
  }

  const char* codec() const override { return codec_.c_str(); }

 private:
  void check(int err, const std::string& what) const {
    if (err < 0) throw Error("cannot write '" + tmp_ + "': " + what + ": " + avError(err));
  }

  // Sends `f` (null: flush) and writes every packet the encoder has ready.
  void encode(AVFrame* f) {
    check(avcodec_send_frame(enc_, f), "encoding");
    for (;;) {
      const int r = avcodec_receive_packet(enc_, packet_);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "encoding");
      av_packet_rescale_ts(packet_, enc_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      check(av_interleaved_write_frame(fmt_, packet_), "writing");
    }
  }

  std::string tmp_, label_, codec_;
  AVFormatContext* fmt_ = nullptr;
  AVCodecContext* enc_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
  std::int64_t pts_ = 0;
  bool opened_ = false;
};

Encoder* openEncoder(const std::string& tmp, const std::string& label, int width, int height, int fps) {
  return new Mp4Encoder(tmp, label, width, height, fps);
}

Probe probe(const std::string& path) {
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
  Probe info;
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

const Module kModule{kVersion, &openEncoder, &probe};

}  // namespace
}  // namespace tcvol::video

extern "C" __attribute__((visibility("default"))) const tcvol::video::Module* tcvol_video_module() { return &tcvol::video::kModule; }
