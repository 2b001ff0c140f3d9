// watercast_video.so (core/media_libav.h): video decoding for recon (thesis Section 3.1)
// through libavformat, libavcodec and libswscale, giving what OpenCV 4.6's FFmpeg backend
// (cv::VideoCapture with CAP_FFMPEG, core/media_module/media_video.cpp) gives, so that a
// patch does not change with the decoder:
// - the stream: the first video stream after avformat_find_stream_info, its codec's default
//   decoder;
// - the properties: width and height of the stream's parameters, the frame count as the
//   stream's nb_frames or else round(duration * fps), fps from avg_frame_rate (else
//   1 / the decoder's time base), duration from the container (else the stream's);
// - the frames: packets of other streams and decode errors skipped up to 512 a frame, the
//   decoder drained at the end, decoding stopped at the first packet it refuses or past
//   nb_frames + 1 frames;
// - the pixels: sws_scale to BGR24 with SWS_BICUBIC at the decoder's coded size into a frame
//   buffer aligned to 32, the stream's width x height of it returned.
// A stream with a display rotation (OpenCV turns it upright) is declined: the caller reads it
// through OpenCV. ffmpeg's log is silenced (the one error line of ../shared/docs/interfaces.md).
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libavutil/frame.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <memory>

#include "core/media_libav.h"

namespace wc::media {

namespace {

constexpr double kEpsZero = 0.000025;  // OpenCV's eps_zero
constexpr int kMaxAttempts = 1 << 9;   // OpenCV's max_number_of_attempts

double r2d(AVRational r) {
  return r.num == 0 || r.den == 0 ? 0. : double(r.num) / double(r.den);
}

class LibavDecoder final : public VideoDecoder {
 public:
  ~LibavDecoder() override {
    sws_freeContext(sws_);
    av_frame_free(&bgr_);
    av_frame_free(&picture_);
    av_packet_free(&packet_);
    avcodec_free_context(&context_);
    avformat_close_input(&ic_);
  }

  // Opens `path`; false when it is not a video this decoder takes.
  bool open(const std::string& path, VideoProps& props) {
    if (avformat_open_input(&ic_, path.c_str(), nullptr, nullptr) < 0) return false;
    if (avformat_find_stream_info(ic_, nullptr) < 0) return false;
    for (unsigned i = 0; i < ic_->nb_streams; ++i) {
      const AVCodecParameters* par = ic_->streams[i]->codecpar;
      if (par->codec_type != AVMEDIA_TYPE_VIDEO) continue;
      const AVCodec* codec = avcodec_find_decoder(par->codec_id);
      if (!codec) continue;
      context_ = avcodec_alloc_context3(codec);
      if (!context_) return false;
      // One thread: the decode is a small part of a frame's work and the other core is busy with
      // the frames before it (the output does not depend on it).
      context_->thread_count = 1;
      if (avcodec_parameters_to_context(context_, par) < 0 ||
          avcodec_open2(context_, codec, nullptr) < 0)
        return false;  // OpenCV gives up here too
      if (par->width && context_->width != par->width) context_->width = par->width;
      if (par->height && context_->height != par->height) context_->height = par->height;
      stream_ = int(i);
      st_ = ic_->streams[i];
      break;
    }
    if (stream_ < 0) return false;
    const auto* matrix = reinterpret_cast<const int32_t*>(
        av_stream_get_side_data(st_, AV_PKT_DATA_DISPLAYMATRIX, nullptr));
    if (matrix && std::lround(av_display_rotation_get(matrix)) % 360 != 0) return false;
    picture_ = av_frame_alloc();
    bgr_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!picture_ || !bgr_ || !packet_) return false;
    width_ = context_->width;
    height_ = context_->height;
    props.width = width_;
    props.height = height_;
    props.fps = fps();
    props.frame_count = double(total_frames());
    props.backend = "FFMPEG";
    return true;
  }

  bool grab() override { return next_frame(); }

  bool read(FrameView& out) override {
    if (!next_frame()) return false;
    if (!picture_->data[0]) return false;
    const int bw = context_->coded_width, bh = context_->coded_height;
    const auto format = AVPixelFormat(picture_->format);
    if (!sws_ || bgr_w_ != bw || bgr_h_ != bh || sws_format_ != format) {
      sws_ = sws_getCachedContext(sws_, bw, bh, format, bw, bh, AV_PIX_FMT_BGR24, SWS_BICUBIC,
                                  nullptr, nullptr, nullptr);
      if (!sws_) return false;
      av_frame_unref(bgr_);
      bgr_->format = AV_PIX_FMT_BGR24;
      bgr_->width = bw;
      bgr_->height = bh;
      if (av_frame_get_buffer(bgr_, 32) != 0) return false;
      bgr_w_ = bw;
      bgr_h_ = bh;
      sws_format_ = format;
    }
    sws_scale(sws_, picture_->data, picture_->linesize, 0, bh, bgr_->data, bgr_->linesize);
    // A stream larger than its coded frames is not a picture to read (channels 0).
    out.channels = width_ > bw || height_ > bh ? 0 : 3;
    out.width = width_;
    out.height = height_;
    out.step = std::size_t(bgr_->linesize[0]);
    out.data = bgr_->data[0];
    return true;
  }

 private:
  double duration_sec() const {
    double sec = double(ic_->duration) / double(AV_TIME_BASE);
    if (sec < kEpsZero) sec = double(st_->duration) * r2d(st_->time_base);
    return sec;
  }
  double fps() const {
    double f = r2d(st_->avg_frame_rate);
    if (f < kEpsZero) f = 1.0 / r2d(context_->time_base);
    return f;
  }
  int64_t total_frames() const {
    int64_t n = st_->nb_frames;
    if (n == 0) n = int64_t(std::floor(duration_sec() * fps() + 0.5));
    return n;
  }

  // The next decoded picture in picture_ (OpenCV's grabFrame).
  bool next_frame() {
    if (st_->nb_frames > 0 && frame_number_ > st_->nb_frames) return false;
    bool valid = avcodec_receive_frame(context_, picture_) >= 0;
    int errors = 0;
    while (!valid) {
      av_packet_unref(packet_);
      const int ret = av_read_frame(ic_, packet_);
      if (ret == AVERROR(EAGAIN)) continue;
      if (ret == AVERROR_EOF) {
        av_packet_unref(packet_);  // a flush packet: data null, size 0
        packet_->stream_index = stream_;
      }  // another error leaves a blank packet (of stream 0), which OpenCV goes on with
      if (packet_->stream_index != stream_) {
        av_packet_unref(packet_);
        if (++errors > kMaxAttempts) break;
        continue;
      }
      if (avcodec_send_packet(context_, packet_) < 0) break;
      const int r = avcodec_receive_frame(context_, picture_);
      if (r >= 0) {
        valid = true;
      } else if (r == AVERROR(EAGAIN)) {
        continue;
      } else if (++errors > kMaxAttempts) {
        break;
      }
    }
    if (valid) ++frame_number_;
    return valid;
  }

  AVFormatContext* ic_ = nullptr;
  AVCodecContext* context_ = nullptr;
  AVStream* st_ = nullptr;
  AVFrame* picture_ = nullptr;
  AVFrame* bgr_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
  AVPixelFormat sws_format_ = AV_PIX_FMT_NONE;
  int stream_ = -1, width_ = 0, height_ = 0, bgr_w_ = 0, bgr_h_ = 0;
  int64_t frame_number_ = 0;
};

class LibavModule final : public VideoModule {
 public:
  std::unique_ptr<VideoDecoder> open_video(const std::string& path,
                                           VideoProps& props) const override {
    av_log_set_level(AV_LOG_QUIET);
    auto d = std::make_unique<LibavDecoder>();
    VideoProps p;
    if (!d->open(path, p)) return nullptr;
    props = p;
    return d;
  }
};

}  // namespace

}  // namespace wc::media

extern "C" __attribute__((visibility("default"))) const wc::media::VideoModule*
watercast_video_module_v1() {
  static const wc::media::LibavModule m;
  return &m;
}
