// Video input for reconstruction (thesis Section 3.1: "the input to our method is a video of
// real water"): any codec ffmpeg decodes, through OpenCV's VideoCapture in the media module
// (core/media.h, opened on the first video; docs/startup.md), read one frame at a
// time as luminance in [0,1] (Rec. 601 weights of the decoded RGB, / 255), so no stage holds
// the decoded clip in colour.
#pragma once
#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/field.h"
#include "core/frame_range.h"

namespace wc {

struct VideoInfo {
  int width = 0, height = 0;
  int reported_frames = 0;  // the container's frame count: approximate for some, 0 if unknown
  double fps = 0.0;         // 0 when the container does not say
  std::string backend;      // the OpenCV backend that opened it (FFMPEG, ...)
};

// An open video. Frames are decoded in order; position() counts the frames decoded so far.
class VideoReader {
 public:
  // Throws Error naming the file when it is missing, a folder, empty, not a video any decoder
  // reads, or has no picture size.
  explicit VideoReader(const std::filesystem::path& path);
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  const VideoInfo& info() const { return info_; }
  const std::filesystem::path& path() const { return path_; }
  int position() const { return position_; }

  // Decodes the next frame as luminance in [0,1]. Returns false at the end of the stream
  // (or where a damaged stream stops decoding).
  bool read(Field& luminance);
  // Decodes the next frame and drops it (no colour conversion). False at the end.
  bool skip();

 private:
  struct Impl;
  std::filesystem::path path_;
  std::unique_ptr<Impl> impl_;
  VideoInfo info_;
  int position_ = 0;
};

// Luminance of one 8-bit BGR image (OpenCV's channel order), Rec. 601: (0.299 R + 0.587 G +
// 0.114 B) / 255. `step` is the byte distance between rows.
Field bgr_to_luminance(const unsigned char* bgr, int width, int height, std::size_t step);

// The exact number of frames, by decoding the whole stream (for containers whose count is
// approximate or missing).
int count_video_frames(const std::filesystem::path& path);

// Frames of a video in order, pulled one at a time. With a range, frames first..last (1-based,
// inclusive): earlier frames are decoded and skipped; a range past the end is a UsageError
// naming --frames with the frame count (counted by decoding when the container's count is
// short or missing), a stream that stops before the frames it claims is an Error naming the
// file and the number of frames decoded. Without a range, every frame to the end of the
// stream; a stream that ends well before its container's count is reported as truncated the
// same way.
class VideoFrames {
 public:
  VideoFrames(VideoReader& reader, const std::optional<FrameRange>& range);
  // The next frame's luminance and its frame number in the video; false when done.
  bool next(Field& luminance, int& frame);
  // The frames read so far (the whole range once next() has returned false).
  FrameRange range() const { return FrameRange{first_, std::max(first_, last_read_)}; }

 private:
  VideoReader& reader_;
  std::optional<FrameRange> wanted_;
  int first_ = 1, last_read_ = 0;
  bool done_ = false;
};

// The same with a callback: sink(t, luminance) for each frame t. Returns the range read.
FrameRange read_video_frames(VideoReader& reader, const std::optional<FrameRange>& range,
                             const std::function<void(int, const Field&)>& sink);

}  // namespace wc
