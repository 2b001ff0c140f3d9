// Video input (thesis Section 3.1) through FFmpeg's libraries in the video module
// (core/media_libav.h: the pixels and properties OpenCV gives, without loading OpenCV), else
// OpenCV's VideoCapture in the media module (core/media.h: FFMPEG first, then GStreamer) for
// what the video module declines or when it is missing; the libraries' log lines silenced
// so that a failure is the one "watercast: error:" line of ../shared/docs/interfaces.md.
#include "recon/video_reader.h"

#include <cmath>
#include <system_error>

#include "core/error.h"
#include "core/media.h"
#include "core/media_libav.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

void check_video_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw Error(path.string() + ": is a folder, expected a video");
  if (!fs::is_regular_file(path, ec)) throw Error(path.string() + ": not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw Error(path.string() + ": cannot read (" + ec.message() + ")");
  if (size == 0) throw Error(path.string() + ": is empty (0 bytes), not a video");
}

int safe_int(double v) {
  if (!std::isfinite(v) || v < 0 || v > 1e9) return 0;
  return int(std::lround(v));
}

}  // namespace

struct VideoReader::Impl {
  std::unique_ptr<media::VideoDecoder> decoder;
};

VideoReader::VideoReader(const fs::path& path) : path_(path), impl_(std::make_unique<Impl>()) {
  check_video_file(path);
  media::VideoProps props;
  if (const media::VideoModule* libav = media::video_module())
    impl_->decoder = libav->open_video(path.string(), props);
  if (!impl_->decoder) {
    props = media::VideoProps();
    impl_->decoder = media::module("to read videos").open_video(path.string(), props);
  }
  if (!impl_->decoder)
    throw Error(path.string() + ": not a video file, or damaged (no decoder could open it)");
  info_.width = safe_int(props.width);
  info_.height = safe_int(props.height);
  info_.reported_frames = safe_int(props.frame_count);
  info_.fps = std::isfinite(props.fps) && props.fps > 0 && props.fps < 1e4 ? props.fps : 0.0;
  info_.backend = props.backend;
  if (info_.width <= 0 || info_.height <= 0)
    throw Error(path.string() + ": has no picture (zero frame size)");
}

VideoReader::~VideoReader() = default;

bool VideoReader::skip() {
  const bool ok = impl_->decoder->grab();
  if (ok) ++position_;
  return ok;
}

bool VideoReader::read(Field& luminance) {
  media::FrameView m;
  if (!impl_->decoder->read(m)) return false;
  if (m.channels == 0)
    throw Error(path_.string() + ": frame " + std::to_string(position_ + 1) +
                " decodes to an unsupported pixel format");
  if (m.width != info_.width || m.height != info_.height)
    throw Error(path_.string() + ": frame " + std::to_string(position_ + 1) + " is " +
                size_text(m.width, m.height) + ", the video is " +
                size_text(info_.width, info_.height));
  if (m.channels == 3) {
    luminance = bgr_to_luminance(m.data, m.width, m.height, m.step);
  } else {
    luminance = Field(m.width, m.height);
    for (int y = 0; y < m.height; ++y) {
      const unsigned char* src = m.data + std::size_t(y) * m.step;
      float* dst = luminance.row(y);
      for (int x = 0; x < m.width; ++x) dst[x] = float(src[x]) / 255.0f;
    }
  }
  ++position_;
  return true;
}

Field bgr_to_luminance(const unsigned char* bgr, int width, int height, std::size_t step) {
  Field f(width, height);
  constexpr float kb = 0.114f / 255.0f, kg = 0.587f / 255.0f, kr = 0.299f / 255.0f;
  for (int y = 0; y < height; ++y) {
    const unsigned char* p = bgr + std::size_t(y) * step;
    float* dst = f.row(y);
    for (int x = 0; x < width; ++x, p += 3) dst[x] = kb * p[0] + kg * p[1] + kr * p[2];
  }
  return f;
}

int count_video_frames(const fs::path& path) {
  VideoReader r(path);
  while (r.skip()) {
  }
  return r.position();
}

namespace {

std::string range_text(const FrameRange& r) {
  return std::to_string(r.first) + "-" + std::to_string(r.last);
}

[[noreturn]] void throw_truncated(const VideoReader& reader, int claimed) {
  throw Error(reader.path().string() + ": truncated or damaged: decoding stopped after " +
              std::to_string(reader.position()) + " frame" + (reader.position() == 1 ? "" : "s") +
              " (the video claims " + std::to_string(claimed) + ")");
}

}  // namespace

VideoFrames::VideoFrames(VideoReader& reader, const std::optional<FrameRange>& range)
    : reader_(reader), wanted_(range) {
  if (reader_.position() != 0)
    throw Error("internal: " + reader_.path().string() + " was already read");
  if (!wanted_) return;
  const FrameRange r = *wanted_;
  first_ = r.first;
  const int claimed = reader_.info().reported_frames;
  if (claimed < r.last) {
    // The container says fewer frames (or nothing): count them by decoding to be sure.
    const int n = count_video_frames(reader_.path());
    if (n < r.last)
      throw UsageError("--frames: " + range_text(r) + " is past the end of " +
                       reader_.path().string() + " (" + std::to_string(n) + " frame" +
                       (n == 1 ? "" : "s") + ")");
  }
  while (reader_.position() < r.first - 1)
    if (!reader_.skip()) throw_truncated(reader_, std::max(claimed, r.last));
}

bool VideoFrames::next(Field& luminance, int& frame) {
  if (done_) return false;
  const int claimed = reader_.info().reported_frames;
  if (wanted_) {
    if (reader_.position() >= wanted_->last) {
      done_ = true;
      return false;
    }
    if (!reader_.read(luminance)) throw_truncated(reader_, std::max(claimed, wanted_->last));
  } else if (!reader_.read(luminance)) {
    // The end of the whole stream. Counts from a duration are approximate, so a shortfall of
    // up to 2% (at least one frame) is allowed; more is a truncated or damaged file.
    done_ = true;
    const int n = reader_.position();
    if (claimed > 0 && n < claimed - std::max(1, claimed / 50)) throw_truncated(reader_, claimed);
    if (n == 0) throw Error(reader_.path().string() + ": has no frames that can be decoded");
    return false;
  }
  frame = last_read_ = reader_.position();
  return true;
}

FrameRange read_video_frames(VideoReader& reader, const std::optional<FrameRange>& range,
                             const std::function<void(int, const Field&)>& sink) {
  VideoFrames frames(reader, range);
  Field lum;
  int t = 0;
  while (frames.next(lum, t)) sink(t, lum);
  return frames.range();
}

}  // namespace wc
