// An RGB(A) image texture read through OpenImageIO (OBJ map_Kd, the HDRI), linear floats,
// bilinear lookup with wrapping in s and clamping in t. 8-bit images are decoded from sRGB.
#pragma once
#include <filesystem>
#include <vector>

#include "render/rgb.h"

namespace wc {

class Texture {
 public:
  // Throws wc::Error "<file>: <reason>" when the file is missing or cannot be decoded.
  explicit Texture(const std::filesystem::path& file);
  Texture(int w, int h, std::vector<Rgb> texels);  // tests, procedural maps
  int width() const { return w_; }
  int height() const { return h_; }
  const Rgb& texel(int x, int y) const { return texels_[std::size_t(y) * w_ + x]; }
  // (u, v) in [0,1]: u to the right, v up (OBJ convention: v = 0 is the image's bottom row).
  Rgb lookup(Vec2f uv) const;

 private:
  int w_ = 0, h_ = 0;
  std::vector<Rgb> texels_;
};

}  // namespace wc
