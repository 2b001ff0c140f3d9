// PNG output (see png_out.h).
#include "export/png_out.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/atomic_file.h"
#include "core/image_io_png.h"

namespace wc {

void write_png(const std::filesystem::path& path, int w, int h, int channels, int bits,
               const void* px) {
  AtomicFile out(path);
  write_png_file(out.temp(), w, h, channels, bits, px, {}, path);
  out.commit();
}

void write_grey_png(const std::filesystem::path& path, const Field& f) {
  std::vector<unsigned char> px(f.size());
  for (std::size_t k = 0; k < f.size(); ++k)
    px[k] = (unsigned char)std::lround(std::clamp(f.data()[k], 0.0f, 1.0f) * 255.0f);
  write_png(path, f.width(), f.height(), 1, 8, px.data());
}

}  // namespace wc
