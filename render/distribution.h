// Piecewise-constant distributions for importance sampling (pbrt-v4 sampling.h,
// PiecewiseConstant1D/2D): a 1-D one over [0, 1) from n non-negative cell weights, and a 2-D
// one over [0, 1)^2 from a w x h grid of weights (row-major, row 0 at y in [0, 1/h)), sampled
// by the marginal over rows and the conditional of the chosen row.
#pragma once
#include <vector>

#include "core/vecmath.h"

namespace wc {

class Distribution1D {
 public:
  explicit Distribution1D(std::vector<float> weights);  // throws on negative / non-finite
  int size() const { return int(func_.size()); }
  double integral() const { return integral_; }  // mean weight; 0: nothing to sample
  // A point in [0, 1) with density func[cell] / integral; `cell` and the density returned.
  float sample(float u, float* pdf, int* cell) const;
  float pdf(float x) const;  // density at x in [0, 1]
  float pdf_cell(int cell) const;

 private:
  std::vector<float> func_;
  std::vector<double> cdf_;  // size n + 1
  double integral_ = 0;
};

class Distribution2D {
 public:
  Distribution2D(int w, int h, const std::vector<float>& weights);
  double integral() const { return marginal_.integral(); }
  // A point (x, y) in [0, 1)^2 and its density with respect to dx dy.
  Vec2f sample(Vec2f u, float* pdf) const;
  float pdf(Vec2f p) const;

 private:
  int w_ = 0, h_ = 0;
  std::vector<Distribution1D> rows_;
  Distribution1D marginal_;
};

}  // namespace wc
