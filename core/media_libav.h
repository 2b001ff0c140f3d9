// The video module (docs/startup.md, docs/recon_pipeline.md "Speed"): recon's video decoding
// through libavformat, libavcodec and libswscale directly, in watercast_video.so beside the
// executable, opened on the first video. FFmpeg's libraries load in ~0.03 s, where the media
// module (core/media.h: OpenCV and OpenImageIO, ~250 shared libraries) took 0.35-0.45 s before
// the first frame. It gives the pixels OpenCV's FFmpeg backend gives (the same demuxing, the
// same decoder, the same swscale conversion to BGR24 with SWS_BICUBIC at the coded size) and the
// same capture properties; a video it does not take the same way (a rotated stream, which
// OpenCV turns upright) is left to the media module, as is every video when this module is
// missing (recon/video_reader.cpp).
#pragma once
#include <memory>
#include <string>

#include "core/media.h"

namespace wc::media {

class VideoModule {
 public:
  // Null when the file does not open as a video here, or is one this module leaves to OpenCV.
  virtual std::unique_ptr<VideoDecoder> open_video(const std::string& path,
                                                   VideoProps& props) const = 0;

 protected:
  ~VideoModule() = default;
};

// The module's one exported symbol, bumped whenever this interface changes.
#define WATERCAST_VIDEO_ENTRY "watercast_video_module_v1"
using VideoEntry = const VideoModule* (*)();  // extern "C" in the module

// The module, opened on the first call: WATERCAST_VIDEO_MODULE when set, else
// watercast_video.so in the folder of the running executable. Null when it cannot be loaded
// (the caller falls back to the media module).
const VideoModule* video_module();

}  // namespace wc::media
