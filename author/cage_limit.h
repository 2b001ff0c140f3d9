// The limit surface through an irregular cage (subdivide.h): where the cage is not a regular
// grid (a disc's centre and the zipped rings round it, disc_cage.h) the Catmull–Clark limit
// at a cage vertex is no tensor-product B-spline filter, so the line-by-line prefilter
// (subdivide_prefilter.h) only approximates its inverse. CageLimit holds the exact limit
// operator at the cage's own vertices (each vertex's limit stencil over the cage, from
// OpenSubdiv: one uniform refinement, then the limit masks) and solves L c = x for the control
// values c by defect correction with the line prefilter P as the approximate inverse:
// c = P x, then c += P (x - L c) until the residual is below tolerance. Where the cage is
// regular P L = I and the correction is zero; elsewhere the residual falls by about an order
// of magnitude an iteration (docs/authoring.md).
#pragma once
#include <functional>
#include <vector>

namespace wc {

class CageLimit {
 public:
  // The cage (as for Far::TopologyDescriptor) and its options: Catmull–Clark, boundary
  // "edge and corner" (subdivide.cpp's).
  CageLimit(int vertices, const std::vector<int>& face_sizes, const std::vector<int>& face_verts);

  // values: vertices × components floats; replaced by the control values whose limit at each
  // cage vertex is the value given (to `tolerance` times the largest |value| of each
  // component, at most `max_iterations` corrections). prefilter: P, in place on such a buffer.
  // Returns the number of corrections made.
  int solve(float* values, int components, const std::function<void(float*, int)>& prefilter,
            double tolerance = 1e-5, int max_iterations = 30) const;

  // The limit at every cage vertex of control values c (vertices × components).
  void apply(const float* c, int components, float* out) const;

 private:
  int vertices_ = 0;
  std::vector<int> start_, index_;  // CSR: vertex v's stencil is [start_[v], start_[v+1])
  std::vector<float> weight_;
};

}  // namespace wc
