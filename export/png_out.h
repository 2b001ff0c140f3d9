// PNG files of the exporters (libpng, core/image_io_png.h), written atomically.
#pragma once
#include <cstdint>
#include <filesystem>

#include "core/field.h"

namespace wc {

// 8-bit (bits 8) or 16-bit (bits 16) samples, `channels` per pixel, rows from the top.
void write_png(const std::filesystem::path& path, int width, int height, int channels, int bits,
               const void* pixels);
// A field in [0, 1] as 8-bit grey (clamped).
void write_grey_png(const std::filesystem::path& path, const Field& f);

}  // namespace wc
