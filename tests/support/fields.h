// Test helper: fields sampled from analytic functions.
#pragma once
#include "core/field.h"

namespace wc::test_support {

inline constexpr double kPi = 3.14159265358979323846;

// The w x h field whose pixel (x, y) is f(x, y) (pixel centres at integer coordinates).
template <class F>
Field make_field(int w, int h, F&& f) {
  Field out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out(x, y) = float(f(double(x), double(y)));
  return out;
}

}  // namespace wc::test_support
