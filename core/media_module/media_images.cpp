// Images through OpenImageIO, inside the media module (core/media.h): every format it reads
// or writes but PNG and EXR on the program's own paths.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "core/media_module/media_impl.h"

namespace wc::media::impl {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

PixelType pixel_type(OIIO::TypeDesc t) {
  switch (OIIO::TypeDesc::BASETYPE(t.basetype)) {
    case OIIO::TypeDesc::UINT8:
      return PixelType::UInt8;
    case OIIO::TypeDesc::UINT16:
      return PixelType::UInt16;
    case OIIO::TypeDesc::INT8:
      return PixelType::Int8;
    case OIIO::TypeDesc::INT16:
      return PixelType::Int16;
    case OIIO::TypeDesc::HALF:
      return PixelType::Half;
    case OIIO::TypeDesc::FLOAT:
      return PixelType::Float;
    default:
      return PixelType::Other;
  }
}

OIIO::TypeDesc type_desc(PixelType t) {
  switch (t) {
    case PixelType::UInt8:
      return OIIO::TypeDesc::UINT8;
    case PixelType::UInt16:
      return OIIO::TypeDesc::UINT16;
    case PixelType::Int8:
      return OIIO::TypeDesc::INT8;
    case PixelType::Int16:
      return OIIO::TypeDesc::INT16;
    case PixelType::Half:
      return OIIO::TypeDesc::HALF;
    default:
      return OIIO::TypeDesc::FLOAT;
  }
}

// Clears OpenImageIO's pending global error text (it is reported by our statuses instead).
void drop_errors() {
  (void)OIIO::geterror();
}

}  // namespace

ImageRead read_image(const std::string& path, const ReadRequest& request) {
  ImageRead r;
  // The reader is picked by the file's extension (or its contents) but not opened yet:
  // OpenImageIO's FFmpeg reader would take a video as an image, and crashes closing some
  // (a 2x2 AVI: found by the bad-input matrix), so movies are refused before it opens them.
  auto in = OIIO::ImageInput::create(path, /*do_open=*/false);
  if (!in) {
    drop_errors();
    r.status = ReadStatus::NotImage;
    return r;
  }
  const std::string format = lower(in->format_name());
  if (format.find("ffmpeg") != std::string::npos || format.find("movie") != std::string::npos) {
    r.status = ReadStatus::IsVideo;
    return r;
  }
  OIIO::ImageSpec opened;
  if (!in->open(path, opened)) {
    (void)in->geterror();
    drop_errors();
    r.status = ReadStatus::NotImage;
    return r;
  }
  const OIIO::ImageSpec& spec = in->spec();
  r.spec.width = spec.width;
  r.spec.height = spec.height;
  r.spec.channels = spec.nchannels;
  r.spec.type = pixel_type(spec.format);
  for (const std::string& name : request.attributes)
    r.spec.attributes.emplace_back(name, spec.get_string_attribute(name));
  const long long w = spec.width, h = spec.height, nc = spec.nchannels;
  if (w <= 0 || h <= 0 || nc <= 0 || w * h > request.max_pixels || nc > 1024) {
    r.status = ReadStatus::BadSize;
    return r;
  }
  r.status = ReadStatus::Ok;
  if (!request.pixels) return r;
  const std::size_t n = std::size_t(w * h * nc);
  bool ok;
  if (request.keep_8bit && r.spec.type == PixelType::UInt8) {
    r.u8.resize(n);
    ok = in->read_image(0, 0, 0, int(nc), OIIO::TypeDesc::UINT8, r.u8.data());
  } else {
    r.f32.resize(n);
    ok = in->read_image(0, 0, 0, int(nc), OIIO::TypeDesc::FLOAT, r.f32.data());
  }
  if (!ok) {
    (void)in->geterror();
    r.status = ReadStatus::Corrupt;
    r.u8.clear();
    r.f32.clear();
  }
  return r;
}

WriteResult write_image(const std::string& path, const ImageSpec& s, PixelType data_type,
                        const void* data) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return {WriteStatus::UnknownFormat, OIIO::geterror()};
  OIIO::ImageSpec spec(s.width, s.height, s.channels, type_desc(s.type));
  if (!s.channel_names.empty()) spec.channelnames = s.channel_names;
  if (s.alpha_channel >= 0) spec.alpha_channel = s.alpha_channel;  // else the spec's default
  if (s.z_channel >= 0) spec.z_channel = s.z_channel;
  for (const auto& [k, v] : s.attributes) spec.attribute(k, v);
  // Straight (unassociated) alpha is written as it is, not un-premultiplied (an int attribute).
  if (s.unassociated_alpha) spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!out->open(path, spec) || !out->write_image(type_desc(data_type), data) || !out->close()) {
    std::string e = out->geterror();
    drop_errors();
    return {WriteStatus::Failed, e.empty() ? "cannot write" : e};
  }
  return {WriteStatus::Ok, ""};
}

}  // namespace wc::media::impl
