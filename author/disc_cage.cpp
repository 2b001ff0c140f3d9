// The rings of a disc's cage and the faces between them (see disc_cage.h).
#include "author/disc_cage.h"

#include <algorithm>
#include <cmath>

namespace wc {

std::vector<int> disc_ring_counts(int width, int height) {
  std::vector<int> n(std::size_t(std::max(height, 0)), width);
  if (height > 0) n[0] = 1;
  for (int j = 1; j < height; ++j) {
    const long want = std::max(3L, std::lround(2 * M_PI * j / kDiscArc));
    if (want >= width) break;  // this ring and every one outside keep the grid's columns
    n[std::size_t(j)] = int(want);
  }
  return n;
}

namespace {

// Squared distance between point a of a ring of n_a at radius r_a and point b of one of n_b at
// r_b (the flat disc: what the zip's choice of diagonal needs).
double dist2(int a, int n_a, double r_a, int b, int n_b, double r_b) {
  const double d = 2 * M_PI * (double(a) / n_a - double(b) / n_b);
  return r_a * r_a + r_b * r_b - 2 * r_a * r_b * std::cos(d);
}

}  // namespace

std::vector<std::vector<RingCorner>> zip_rings(int n_in, double r_in, int n_out, double r_out) {
  std::vector<std::vector<RingCorner>> faces;
  int a = 0, b = 0;
  while (a < n_in || b < n_out) {
    // The middles of the next inner and outer segments, in turns.
    const double mid_in = (a + 0.5) / n_in, mid_out = (b + 0.5) / n_out;
    const bool quad =
        a < n_in && b < n_out && std::abs(mid_in - mid_out) < 0.5 / std::max(n_in, n_out);
    if (quad) {
      std::vector<RingCorner> f = {{false, a}, {true, b}, {true, b + 1}, {false, a + 1}};
      // The diagonal 0-2 (inner a to outer b+1) against 1-3 (outer b to inner a+1).
      if (n_in != n_out && dist2(a, n_in, r_in, b + 1, n_out, r_out) >
                               dist2(a + 1, n_in, r_in, b, n_out, r_out) * (1 + 1e-9))
        std::rotate(f.begin(), f.begin() + 1, f.end());
      faces.push_back(std::move(f));
      ++a, ++b;
    } else if (b >= n_out || (a < n_in && mid_in < mid_out)) {
      faces.push_back({{false, a}, {true, b}, {false, a + 1}});  // over the inner segment
      ++a;
    } else {
      faces.push_back({{false, a}, {true, b}, {true, b + 1}});  // over the outer segment
      ++b;
    }
  }
  return faces;
}

}  // namespace wc
