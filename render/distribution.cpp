// Piecewise-constant 1-D and 2-D distributions (render/distribution.h). CDFs in double so a
// cell of weight 1e-7 of the total keeps its share.
#include "render/distribution.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/field.h"

namespace wc {
namespace {

std::vector<float> row_sums(int w, int h, const std::vector<float>& weights) {
  if (w <= 0 || h <= 0 || weights.size() != std::size_t(w) * std::size_t(h))
    throw Error("distribution: " + std::to_string(weights.size()) + " weights for " +
                size_text(w, h));
  std::vector<float> m(h);
  for (int y = 0; y < h; ++y) {
    double s = 0;
    for (int x = 0; x < w; ++x) s += weights[std::size_t(y) * w + x];
    m[y] = float(s / w);
  }
  return m;
}

}  // namespace

Distribution1D::Distribution1D(std::vector<float> weights) : func_(std::move(weights)) {
  if (func_.empty()) throw Error("distribution: no cells");
  const std::size_t n = func_.size();
  cdf_.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(func_[i] >= 0.f) || !std::isfinite(func_[i]))
      throw Error("distribution: weight " + std::to_string(i) + " is negative or not finite");
    cdf_[i + 1] = cdf_[i] + double(func_[i]) / double(n);
  }
  integral_ = cdf_[n];
  if (integral_ > 0)
    for (double& c : cdf_) c /= integral_;
}

float Distribution1D::sample(float u, float* pdf, int* cell) const {
  const int n = size();
  if (!(integral_ > 0)) {  // nothing to sample: uniform, density reported 0
    if (pdf) *pdf = 0.f;
    if (cell) *cell = std::clamp(int(u * float(n)), 0, n - 1);
    return u;
  }
  // The last cell whose cdf <= u, skipping cells of zero weight.
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), double(u));
  int i = std::clamp(int(it - cdf_.begin()) - 1, 0, n - 1);
  while (i > 0 && func_[i] == 0.f) --i;
  while (i < n - 1 && func_[i] == 0.f) ++i;
  const double span = cdf_[i + 1] - cdf_[i];
  double du = span > 0 ? (double(u) - cdf_[i]) / span : 0.5;
  du = std::clamp(du, 0.0, 1.0);
  if (pdf) *pdf = pdf_cell(i);
  if (cell) *cell = i;
  const float x = float((i + du) / n);
  return std::min(x, 0x1.fffffep-1f);
}

float Distribution1D::pdf_cell(int cell) const {
  if (!(integral_ > 0) || cell < 0 || cell >= size()) return 0.f;
  return float(double(func_[cell]) / integral_);
}

float Distribution1D::pdf(float x) const {
  const int i = std::clamp(int(x * float(size())), 0, size() - 1);
  return pdf_cell(i);
}

Distribution2D::Distribution2D(int w, int h, const std::vector<float>& weights)
    : w_(w), h_(h), marginal_(row_sums(w, h, weights)) {
  rows_.reserve(h);
  for (int y = 0; y < h; ++y)
    rows_.emplace_back(std::vector<float>(weights.begin() + std::ptrdiff_t(y) * w,
                                          weights.begin() + std::ptrdiff_t(y + 1) * w));
}

Vec2f Distribution2D::sample(Vec2f u, float* pdf) const {
  float pm = 0.f, pc = 0.f;
  int row = 0;
  const float y = marginal_.sample(u.y, &pm, &row);
  const float x = rows_[row].sample(u.x, &pc, nullptr);
  if (pdf) *pdf = pm * pc;
  return {x, y};
}

float Distribution2D::pdf(Vec2f p) const {
  const int y = std::clamp(int(p.y * float(h_)), 0, h_ - 1);
  const int x = std::clamp(int(p.x * float(w_)), 0, w_ - 1);
  return marginal_.pdf_cell(y) * rows_[y].pdf_cell(x);
}

}  // namespace wc
