// The grid transfers of the flow's multigrid solver (recon/mass_flow_solver.cpp) in the split
// row layout (each row's even columns, then its odd ones): bilinear prolongation P from a
// level to the next finer one (coarse coordinate i/2 - 1/4 of fine index i, clamped), the
// restriction Pᵀ / 4, and the 2x2-cell averages that coarsen the system's coefficients.
#pragma once
#include <vector>

#include "core/field.h"

namespace wc {

// Position of column x in a split row of width w.
inline int split_pos(int x, int w) {
  return (x & 1) ? (w + 1) / 2 + x / 2 : x / 2;
}

// Bilinear taps of fine index i (position q) on a coarse axis of n cells: coarse coordinate
// i/2 - 1/4 (cell centres), clamped; i0, i1 are coarse positions.
struct TransferTap {
  int i0, i1;
  float w0, w1;
};

// The row taps inverted for the restriction c = Pᵀ f: coarse position c gathers w[k] f[q[k]]
// for k < n, in increasing q (the order a scatter over q would add them, so the sums are the
// same floats); a gather has no store-to-load chains and runs ~2x faster than the scatter.
struct TransferGather {
  static constexpr int kMax = 8;
  int n = 0;
  int q[kMax];
  float w[kMax];
};

// The taps of a w x h level into its coarser level ((w+1)/2 x (h+1)/2): tx along the split
// rows, gx its inverse, ty down the columns (natural order).
struct TransferTaps {
  std::vector<TransferTap> tx, ty;
  std::vector<TransferGather> gx;
};
void transfer_taps(int w, int h, TransferTaps& t);

// Average of each 2x2 cell (a missing last row / column repeats the one before), split layout.
void restrict_cells(const Field& f, Field& c);

// c = Pᵀ f / 4; tmp: a (w+1)/2 x h buffer.
void restrict_transpose(const TransferTaps& t, Field& tmp, const Field& f, Field& c);

// fine += P coarse.
void prolong_add(const TransferTaps& t, const Field& coarse, Field& fine);

}  // namespace wc
