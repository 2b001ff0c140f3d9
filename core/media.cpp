// Opening the media module (see media.h) on first use.
#include "core/media.h"

#include <mutex>

#include "core/error.h"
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

ImageRead read_image_file(const std::string& path, const ReadRequest& request,
                          const char* video_note) {
  ImageRead r = module(("to read " + path).c_str()).read_image(path, request);
  switch (r.status) {
    case ReadStatus::Ok:
      return r;
    case ReadStatus::IsVideo:
      throw Error(path + ": is a video, expected an image" + video_note);
    case ReadStatus::BadSize:
      throw Error(path + ": unreasonable image size");
    case ReadStatus::Corrupt:
      throw Error(path + ": truncated or corrupt image");
    case ReadStatus::NotImage:
      break;
  }
  throw Error(path + ": not a readable image");
}

}  // namespace wc::media
