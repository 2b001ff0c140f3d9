// PNG output (see png_out.h).
#include "export/png_out.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wc {

void write_png(const std::filesystem::path& path, int w, int h, int channels, int bits,
               const void* px) {
  AtomicFile out(path);
  const OIIO::TypeDesc type = bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  auto img = OIIO::ImageOutput::create(out.temp().string());
  const OIIO::ImageSpec spec(w, h, channels, type);
  if (!img || !img->open(out.temp().string(), spec) || !img->write_image(type, px) || !img->close())
    throw Error(path.string() + ": cannot write");
  out.commit();
}

void write_grey_png(const std::filesystem::path& path, const Field& f) {
  std::vector<unsigned char> px(f.size());
  for (std::size_t k = 0; k < f.size(); ++k)
    px[k] = (unsigned char)std::lround(std::clamp(f.data()[k], 0.0f, 1.0f) * 255.0f);
  write_png(path, f.width(), f.height(), 1, 8, px.data());
}

}  // namespace wc
