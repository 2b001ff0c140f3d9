#include "core/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/exr_io.h"

namespace wc {

Field read_grey_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw Error(path.string() + ": is a folder, expected an image");
  // The reader is picked by the file's extension (or its contents) but not opened yet:
  // OpenImageIO's FFmpeg reader would take a video as an image, and crashes closing some
  // (a 2x2 AVI: found by the bad-input matrix), so movies are refused before it opens them.
  auto in = OIIO::ImageInput::create(path.string(), /*do_open=*/false);
  if (!in) {
    OIIO::geterror();
    throw Error(path.string() + ": not a readable image");
  }
  std::string format = in->format_name();
  std::transform(format.begin(), format.end(), format.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (format.find("ffmpeg") != std::string::npos || format.find("movie") != std::string::npos)
    throw Error(path.string() + ": is a video, expected an image (recon reads videos)");
  OIIO::ImageSpec opened;
  if (!in->open(path.string(), opened)) {
    in->geterror();
    OIIO::geterror();
    throw Error(path.string() + ": not a readable image");
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  if (w <= 0 || h <= 0 || nc <= 0 || (long long)w * h > (1ll << 28))
    throw Error(path.string() + ": unreasonable image size");
  const bool eight_bit = spec.format == OIIO::TypeDesc::UINT8;
  std::vector<float> buf(std::size_t(w) * h * nc);
  bool ok;
  if (eight_bit) {
    std::vector<std::uint8_t> bytes(buf.size());
    ok = in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, bytes.data());
    for (std::size_t i = 0; i < bytes.size(); ++i) buf[i] = float(bytes[i]) / 255.0f;
  } else {
    ok = in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, buf.data());
  }
  if (!ok) {
    in->geterror();
    throw Error(path.string() + ": truncated or corrupt image");
  }
  Field f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* p = &buf[(std::size_t(y) * w + x) * nc];
      f(x, y) = nc >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
    }
  // Float images (EXR, TIFF...) may hold NaN or Inf: refused, the pixel named.
  const auto bad = first_non_finite(f);
  if (bad >= 0)
    throw Error(path.string() + ": non-finite value at pixel (" + std::to_string(bad % w) + "," +
                std::to_string(bad / w) + ")");
  return f;
}

void write_rgb_image(const std::filesystem::path& path, const RgbImage& img) {
  AtomicFile out(path);
  auto o = OIIO::ImageOutput::create(path.string());
  if (!o) {
    OIIO::geterror();
    throw Error(path.string() + ": unknown image format (extension)");
  }
  OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
  if (!o->open(out.temp().string(), spec) ||
      !o->write_image(OIIO::TypeDesc::UINT8, img.pixels.data()) || !o->close())
    throw Error(path.string() + ": cannot write image (" + o->geterror() + ")");
  out.commit();
}

void write_float_exr(const std::filesystem::path& path, const Field& f, const char* channel) {
  AtomicFile out(path);
  try {
    write_exr(out.temp(), {{channel, &f, ChannelType::Float}});
  } catch (const Error&) {  // names the temporary: name the output instead
    throw Error(path.string() + ": cannot write EXR");
  }
  out.commit();
}

}  // namespace wc
