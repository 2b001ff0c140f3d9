// Inside watercast_media.so (core/media.h): the OpenImageIO half (media_images.cpp) and the
// OpenCV half (media_video.cpp), gathered into the exported Module by media_module.cpp.
#pragma once
#include <memory>
#include <string>

#include "core/media.h"

namespace wc::media::impl {

ImageRead read_image(const std::string& path, const ReadRequest& request);
WriteResult write_image(const std::string& path, const ImageSpec& spec, PixelType data_type,
                        const void* data);
std::unique_ptr<VideoDecoder> open_video(const std::string& path, VideoProps& props);
std::unique_ptr<VideoEncoder> create_ffv1_video(const std::string& path, int width, int height,
                                                double fps);

}  // namespace wc::media::impl
