// The exported entry of watercast_media.so (core/media.h).
#include "core/media_module/media_impl.h"

namespace wc::media {

namespace {

class MediaModule final : public Module {
 public:
  ImageRead read_image(const std::string& path, const ReadRequest& request) const override {
    return impl::read_image(path, request);
  }
  WriteResult write_image(const std::string& path, const ImageSpec& spec, PixelType data_type,
                          const void* data) const override {
    return impl::write_image(path, spec, data_type, data);
  }
  std::unique_ptr<VideoDecoder> open_video(const std::string& path,
                                           VideoProps& props) const override {
    return impl::open_video(path, props);
  }
  std::unique_ptr<VideoEncoder> create_ffv1_video(const std::string& path, int width, int height,
                                                  double fps) const override {
    return impl::create_ffv1_video(path, width, height, fps);
  }
};

}  // namespace

}  // namespace wc::media

extern "C" __attribute__((visibility("default"))) const wc::media::Module*
watercast_media_module_v1() {
  static const wc::media::MediaModule m;
  return &m;
}
