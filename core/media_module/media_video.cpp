// Video through OpenCV, inside the media module (core/media.h): decoding for recon
// (recon/video_reader.h; thesis Section 3.1) with the FFMPEG backend, then GStreamer; FFV1
// encoding for the synthetic clips of the tests (recon/synthetic_water.h). ffmpeg's and
// OpenCV's own log lines are silenced so that a failure is the one "watercast: error:" line
// of ../shared/docs/interfaces.md.
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cstdlib>

#include "core/media_module/media_impl.h"

namespace wc::media::impl {

namespace {

// OpenCV reads OPENCV_FFMPEG_LOGLEVEL when its ffmpeg backend starts (the first open), so this
// must run before any capture is created. AV_LOG_QUIET is -8. An explicit setting wins.
void silence_video_logs() {
  static const bool done = [] {
    ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)done;
}

class CvDecoder final : public VideoDecoder {
 public:
  cv::VideoCapture cap;
  bool grab() override {
    try {
      return cap.grab();
    } catch (const cv::Exception&) {
      return false;
    }
  }
  bool read(FrameView& out) override {
    try {
      if (!cap.read(frame_) || frame_.empty()) return false;
    } catch (const cv::Exception&) {
      return false;
    }
    out.width = frame_.cols;
    out.height = frame_.rows;
    out.channels = frame_.type() == CV_8UC3 ? 3 : frame_.type() == CV_8UC1 ? 1 : 0;
    out.step = frame_.step[0];
    out.data = frame_.data;
    return true;
  }

 private:
  cv::Mat frame_;
};

class CvEncoder final : public VideoEncoder {
 public:
  CvEncoder(int w, int h) : grey_(h, w, CV_8UC1) {}
  cv::VideoWriter out;
  void write_grey(const std::uint8_t* pixels) override {
    std::copy(pixels, pixels + grey_.total(), grey_.data);
    cv::cvtColor(grey_, bgr_, cv::COLOR_GRAY2BGR);
    out.write(bgr_);
  }
  void close() override { out.release(); }

 private:
  cv::Mat grey_, bgr_;
};

}  // namespace

std::unique_ptr<VideoDecoder> open_video(const std::string& path, VideoProps& props) {
  silence_video_logs();
  auto d = std::make_unique<CvDecoder>();
  cv::VideoCapture& cap = d->cap;
  bool ok = false;
  try {
    ok = cap.open(path, cv::CAP_FFMPEG) && cap.isOpened();
    // Then the other file backend. Not CAP_ANY: that also probes the camera backends
    // (dc1394 enumerates USB devices and leaks them, which LeakSanitizer reports).
    if (!ok) ok = cap.open(path, cv::CAP_GSTREAMER) && cap.isOpened();
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) return nullptr;
  props.width = cap.get(cv::CAP_PROP_FRAME_WIDTH);
  props.height = cap.get(cv::CAP_PROP_FRAME_HEIGHT);
  props.frame_count = cap.get(cv::CAP_PROP_FRAME_COUNT);
  props.fps = cap.get(cv::CAP_PROP_FPS);
  props.backend = cap.getBackendName();
  return d;
}

std::unique_ptr<VideoEncoder> create_ffv1_video(const std::string& path, int width, int height,
                                                double fps) {
  silence_video_logs();
  auto e = std::make_unique<CvEncoder>(width, height);
  bool ok = false;
  try {
    ok = e->out.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), fps,
                     cv::Size(width, height), true);
  } catch (const cv::Exception&) {
    ok = false;
  }
  return ok ? std::move(e) : nullptr;
}

}  // namespace wc::media::impl
