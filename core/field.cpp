#include "core/field.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/error.h"

namespace wc {

Field::Field(int width, int height, float value) : w_(width), h_(height) {
  if (width < 0 || height < 0) throw Error("negative field size");
  data_.assign(std::size_t(width) * std::size_t(height), value);
}

float Field::clamped(int x, int y) const {
  x = std::clamp(x, 0, w_ - 1);
  y = std::clamp(y, 0, h_ - 1);
  return (*this)(x, y);
}

float Field::sample(float x, float y) const {
  x = std::clamp(x, 0.0f, float(w_ - 1));
  y = std::clamp(y, 0.0f, float(h_ - 1));
  const int x0 = std::min(int(x), w_ - 1), y0 = std::min(int(y), h_ - 1);
  const int x1 = std::min(x0 + 1, w_ - 1), y1 = std::min(y0 + 1, h_ - 1);
  const float fx = x - float(x0), fy = y - float(y0);
  const float a = (*this)(x0, y0) * (1 - fx) + (*this)(x1, y0) * fx;
  const float b = (*this)(x0, y1) * (1 - fx) + (*this)(x1, y1) * fx;
  return a * (1 - fy) + b * fy;
}

void Field::fill(float v) {
  std::fill(data_.begin(), data_.end(), v);
}

double mean(const Field& f) {
  if (f.empty()) return 0.0;
  double s = 0;
  for (std::size_t i = 0; i < f.size(); ++i) s += f.data()[i];
  return s / double(f.size());
}

std::int64_t first_non_finite(const Field& f) {
  // Blocks scanned without an early exit (the exponent test on the bits vectorises; a loop
  // that may leave early does not), the first bad block then searched.
  constexpr std::size_t kBlock = 1024;
  const float* d = f.data();
  for (std::size_t b = 0; b < f.size(); b += kBlock) {
    const std::size_t e = std::min(f.size(), b + kBlock);
    std::uint32_t bad = 0;
    for (std::size_t i = b; i < e; ++i) {
      std::uint32_t bits;
      std::memcpy(&bits, d + i, sizeof bits);
      bad |= std::uint32_t((bits & 0x7f800000u) == 0x7f800000u);
    }
    if (!bad) continue;
    for (std::size_t i = b; i < e; ++i)
      if (!std::isfinite(d[i])) return std::int64_t(i);
  }
  return -1;
}

}  // namespace wc
