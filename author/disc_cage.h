// The cage of a disc round its centre (subdivide.h): how many vertices each ring keeps and how
// two rings with different counts are joined, so the pole is meshed without a fan of slivers.
// Ring j (radius j rows) keeps n_j vertices at θ = 2π i/n_j, n_j = round(2π j/a) (a = kDiscArc
// rows of arc a segment, at least 3: 6 round the centre, a hexagon) until that reaches the
// grid's W columns, then W (the grid itself): the segment counts grow in proportion to the
// radius, whatever W's divisors (a prime W too), and the cells stay about one row square. Two rings
// with different counts are zipped by angle: a quad where the inner and the outer segment face each
// other (their middles less than half an outer segment apart), a triangle over the segment that is
// behind otherwise, so the faces stay close to the grid's squares and the triangles close to
// equilateral. docs/authoring.md gives the figures.
#pragma once
#include <vector>

namespace wc {

// Rows of arc a segment of a reduced ring: where the grid's W columns are closer than this the
// ring keeps fewer (the full rings from there out have about this much or more).
inline constexpr double kDiscArc = 1.0;

// n_j for j = 0..H-1 (n_0 = 1: the centre); non-decreasing, W from the first full ring out.
std::vector<int> disc_ring_counts(int width, int height);

// One corner of a face between ring j (inner) and ring j+1 (outer): index 0..n of that ring
// (index n is vertex 0 again, reached going round: its s is 1).
struct RingCorner {
  bool outer = false;
  int index = 0;
};

// The faces between an inner ring of n_in vertices at radius r_in and an outer ring of n_out
// at r_out (any units), going round in increasing θ from θ = 0, each face's corners in the
// order inner, outer..., inner (the grid's quad (i,j), (i,j+1), (i+1,j+1), (i+1,j)). A quad
// starts at the corner that makes the diagonal 0-2 its shorter one (a split into (0,1,2),
// (0,2,3) gives the better triangles). Equal counts give the grid's quads.
std::vector<std::vector<RingCorner>> zip_rings(int n_in, double r_in, int n_out, double r_out);

}  // namespace wc
