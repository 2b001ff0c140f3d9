// Opening the media module (see media.h) on first use.
#include "core/media.h"

#include <mutex>

#include "core/media_loader.h"

namespace wc::media {

namespace {
constexpr const char* kFile = "watercast_media.so";
constexpr const char* kEnv = "WATERCAST_MEDIA_MODULE";
}  // namespace

std::string module_path() {
  return module_location(kFile, kEnv);
}

const Module& module(const char* purpose) {
  // Opened once; a failed open throws, and the next call tries (and reports) again.
  static std::mutex mutex;
  static const Module* loaded = nullptr;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!loaded)
    loaded =
        reinterpret_cast<MediaEntry>(module_entry(kFile, kEnv, WATERCAST_MEDIA_ENTRY, purpose))();
  return *loaded;
}

}  // namespace wc::media
