// Opening the video module (see media_libav.h) on first use.
#include "core/media_libav.h"

#include <mutex>

#include "core/error.h"
#include "core/media_loader.h"

namespace wc::media {

const VideoModule* video_module() {
  // Tried once: a module that does not load stays unloaded for the process.
  static std::once_flag once;
  static const VideoModule* loaded = nullptr;
  std::call_once(once, [] {
    try {
      loaded =
          reinterpret_cast<VideoEntry>(module_entry("watercast_video.so", "WATERCAST_VIDEO_MODULE",
                                                    WATERCAST_VIDEO_ENTRY, "to read videos"))();
    } catch (const Error&) {
      loaded = nullptr;
    }
  });
  return loaded;
}

}  // namespace wc::media
