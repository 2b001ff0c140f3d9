// A 2D float field, row-major, 64-byte aligned rows storage. x is the column, y the row.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "core/field_memory.h"

namespace wc {

template <typename T, std::size_t Align = 64>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <typename U>
  AlignedAllocator(const AlignedAllocator<U, Align>&) {}
  template <typename U>
  struct rebind {
    using other = AlignedAllocator<U, Align>;
  };
  static_assert(Align <= 64, "field memory is 64-byte aligned");
  // Large buffers come from the field pool (core/field_memory.h), small ones from new.
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_field_memory(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { free_field_memory(p, n * sizeof(T)); }
  bool operator==(const AlignedAllocator&) const { return true; }
  bool operator!=(const AlignedAllocator&) const { return false; }
};

class Field {
 public:
  Field() = default;
  Field(int width, int height, float value = 0.0f);

  int width() const { return w_; }
  int height() const { return h_; }
  std::size_t size() const { return data_.size(); }
  bool empty() const { return data_.empty(); }
  bool same_size(const Field& o) const { return w_ == o.w_ && h_ == o.h_; }

  float& operator()(int x, int y) { return data_[std::size_t(y) * w_ + x]; }
  float operator()(int x, int y) const { return data_[std::size_t(y) * w_ + x]; }
  float* row(int y) { return data_.data() + std::size_t(y) * w_; }
  const float* row(int y) const { return data_.data() + std::size_t(y) * w_; }
  float* data() { return data_.data(); }
  const float* data() const { return data_.data(); }

  // Value at (x, y) with coordinates clamped to the field (border copies nearest pixel).
  float clamped(int x, int y) const;
  // Bilinear sample; pixel (i, j) has its centre at (i, j); clamp-to-edge outside.
  float sample(float x, float y) const;

  void fill(float v);

 private:
  int w_ = 0, h_ = 0;
  std::vector<float, AlignedAllocator<float>> data_;
};

// Basic statistics used across the stages.
double mean(const Field& f);
// Index of the first non-finite value, or -1 when all are finite.
std::int64_t first_non_finite(const Field& f);

// "WxH", the way error messages give a size.
inline std::string size_text(std::int64_t w, std::int64_t h) {
  return std::to_string(w) + "x" + std::to_string(h);
}
inline std::string size_text(const Field& f) {
  return size_text(f.width(), f.height());
}

}  // namespace wc
