// The inverse of the cubic B-spline sampling filter on the subdivision cage (issue 12,
// "subdivision that keeps the waves"). On a regular quad grid the Catmull–Clark limit surface
// is the uniform bicubic B-spline of the cage, whose value at a cage vertex is the separable
// mask (1, 4, 1)/6 along each grid direction; with the boundary rule "edge and corner" a
// boundary vertex's limit is the same mask along the boundary and the identity across it, a
// corner's the identity. Solving that filter for the cage, line by line (Thomas's algorithm on
// an open line whose end values stay, the exact periodic recursive filter of Unser, Aldroubi
// and Eden 1991, pole z = √3 - 2, on a line closed round), makes the limit surface pass through
// the given values at the cage's vertices.
#pragma once
#include <cstddef>

namespace wc {

// Replaces the n values line[k * stride + c] (k = 0..n-1, c = 0..components-1) by cage values
// whose B-spline limit at vertex k is the old value k. periodic: the line closes round (vertex
// n-1 neighbours vertex 0); otherwise its two end values are kept (the boundary rule).
void bspline_prefilter_line(float* line, std::size_t stride, int n, int components, bool periodic);

// The B-spline limit filter itself (the forward direction, for tests): (x[k-1] + 4x[k] + x[k+1])/6,
// the ends kept on an open line.
void bspline_limit_line(float* line, std::size_t stride, int n, int components, bool periodic);

}  // namespace wc
