// One vector per grid point of a base surface (author/shape.h BaseGrid: its points, normals and
// tangents), stored per point (strip, disc, ring: W·H values) or separable, the sum of a
// column's and a row's part, col[x] + row[y] (W + H values). The rectangle is separable: its
// point (x dx − size_x/2, size_y/2 − y dy, 0) is (x dx − size_x/2, 0, 0) + (0, size_y/2 − y dy, 0)
// exactly (adding a zero component is exact), its normal and tangents constant, so a 1001²
// rectangle's grid takes 48 KB instead of 96 MB (docs/rendering.md "Memory"). Read-only once
// made; operator[] returns a const value, so writing through it does not compile.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "core/mesh.h"

namespace wc {

class BaseField {
 public:
  BaseField() = default;
  // Stored: values[y * width + x].
  explicit BaseField(std::vector<Vec3d> values) : stored_(std::move(values)) {}
  // Separable: value(x, y) = column[x] + row[y].
  BaseField(std::vector<Vec3d> column, std::vector<Vec3d> row)
      : column_(std::move(column)), row_(std::move(row)) {}

  bool stored() const { return column_.empty(); }
  std::size_t size() const { return stored() ? stored_.size() : column_.size() * row_.size(); }
  // The value at grid point (x, y) of a grid `width` wide (a stored field's own width).
  Vec3d at(int x, int y, int width) const {
    if (stored()) return stored_[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    return column_[std::size_t(x)] + row_[std::size_t(y)];
  }
  // The value at flat index i = y * width + x.
  const Vec3d operator[](std::size_t i) const {
    if (stored()) return stored_[i];
    const std::size_t w = column_.size();
    return column_[i % w] + row_[i / w];
  }

 private:
  std::vector<Vec3d> stored_;
  std::vector<Vec3d> column_, row_;
};

}  // namespace wc
