// Ordinary images: greyscale input, 8-bit RGB output, float EXR output. PNG and EXR go through
// libpng and OpenEXR directly (core/image_io_png.h, core/exr_io.h); every other format through
// OpenImageIO in the media module, loaded on first use (core/media.h, docs/startup.md).
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/field.h"

namespace wc {

// Reads an image as grey brightness in [0,1]. For 8-bit files the value is exactly
// byte/255, 16-bit ones value/65535 (a colour image is converted with Rec. 601 luma weights
// first; alpha is ignored). An EXR gives its Y channel, the luma of R, G, B, or its one
// channel. Throws Error naming the file when it is missing or unreadable.
Field read_grey_image(const std::filesystem::path& path);

// An 8-bit RGB image, row-major, 3 bytes a pixel.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(std::size_t(w) * h * 3, 0) {}
  std::uint8_t* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * 3; }
};

// Writes PNG (libpng) or JPEG, TIFF, ... (the media module) by extension, atomically.
void write_rgb_image(const std::filesystem::path& path, const RgbImage& img);
// Writes one float channel (named `channel`) to an EXR, atomically.
void write_float_exr(const std::filesystem::path& path, const Field& f, const char* channel = "Y");

}  // namespace wc
