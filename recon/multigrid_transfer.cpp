// The multigrid's grid transfers (multigrid_transfer.h): the same code as before it moved here
// from recon/mass_flow_solver.cpp, compiled for the flow stencils' vectors (recon/CMakeLists.txt)
// while the dense coarsest solve (Eigen) stays in mass_flow_solver.cpp, whose kernels round
// differently with AVX. Each output element is the same float operations in the same order.
#include "recon/multigrid_transfer.h"

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "core/field_buffer.h"
#include "recon/solve_rows.h"

namespace wc {

namespace {

// The taps of every fine index along an axis (TransferTap), at split positions when split.
std::vector<TransferTap> taps(int fine, int coarse, bool split) {
  std::vector<TransferTap> t(static_cast<std::size_t>(fine));
  for (int i = 0; i < fine; ++i) {
    const float x = std::clamp(0.5f * float(i) - 0.25f, 0.0f, float(coarse - 1));
    const int i0 = std::min(int(x), coarse - 1), i1 = std::min(i0 + 1, coarse - 1);
    const float w1 = x - float(i0);
    const int q = split ? split_pos(i, fine) : i;
    t[std::size_t(q)] = {split ? split_pos(i0, coarse) : i0, split ? split_pos(i1, coarse) : i1,
                         1.0f - w1, w1};
  }
  return t;
}

// The taps inverted (TransferGather).
std::vector<TransferGather> invert_taps(const std::vector<TransferTap>& t, int coarse) {
  std::vector<TransferGather> g(static_cast<std::size_t>(coarse));
  const auto add = [&](int c, int q, float w) {
    TransferGather& e = g[std::size_t(c)];
    if (e.n == TransferGather::kMax)
      throw Error("internal: multigrid restriction with too many taps");
    e.q[e.n] = q;
    e.w[e.n] = w;
    ++e.n;
  };
  for (std::size_t q = 0; q < t.size(); ++q) {
    add(t[q].i0, int(q), t[q].w0);
    add(t[q].i1, int(q), t[q].w1);
  }
  return g;
}

// o += the row taps of `row` (coarse, split layout) at every fine position. Away from the
// borders the taps follow the half-pixel pattern: natural fine columns 4k..4k+3 read the
// coarse columns 2k-1..2k+2, i.e. the split halves E (even) and O (odd) at k-1, k, k+1,
// with the weights 0.25 and 0.75 (the taps' own 1 - w1 and w1): written out so the loop
// vectorises, the same floats in the same order; the border columns use the taps.
void add_prolonged_row(const std::vector<TransferTap>& tx, const float* __restrict row, int cw,
                       float* __restrict o, int w) {
  const auto by_taps = [&](int i) {
    const TransferTap& t = tx[std::size_t(split_pos(i, w))];
    o[split_pos(i, w)] += t.w0 * row[std::size_t(t.i0)] + t.w1 * row[std::size_t(t.i1)];
  };
  // Interior groups k: 1 <= k, fine 4k + 3 < w and coarse 2k + 2 <= cw - 1 (no clamping).
  const int k1 = cw >= 3 ? std::min((cw - 3) / 2, (w - 4) / 4) : 0;
  if (k1 < 1) {
    for (int i = 0; i < w; ++i) by_taps(i);
    return;
  }
  const int ne = (w + 1) / 2, cne = (cw + 1) / 2;
  const float* __restrict E = row;
  const float* __restrict O = row + cne;
  float* __restrict oe = o;       // fine even columns 2m at m
  float* __restrict oo = o + ne;  // fine odd columns 2m + 1 at m
  for (int i = 0; i < 4; ++i) by_taps(i);
  for (int k = 1; k <= k1; ++k) {
    oe[2 * k] += 0.25f * O[k - 1] + 0.75f * E[k];      // fine 4k
    oe[2 * k + 1] += 0.25f * E[k] + 0.75f * O[k];      // fine 4k + 2
    oo[2 * k] += 0.75f * E[k] + 0.25f * O[k];          // fine 4k + 1
    oo[2 * k + 1] += 0.75f * O[k] + 0.25f * E[k + 1];  // fine 4k + 3
  }
  for (int i = 4 * (k1 + 1); i < w; ++i) by_taps(i);
}

}  // namespace

// Average of each 2x2 cell (a missing last row / column repeats the one before), split layout.
void restrict_cells(const Field& f, Field& c) {
  const int w = f.width(), h = f.height(), cw = (w + 1) / 2, ch = (h + 1) / 2;
  ensure_size(c, cw, ch);
  for (int j = 0; j < ch; ++j) {
    const float *r0 = f.row(2 * j), *r1 = f.row(std::min(2 * j + 1, h - 1));
    float* o = c.row(j);
    for (int i = 0; i < cw; ++i) {
      const int q0 = split_pos(2 * i, w), q1 = split_pos(std::min(2 * i + 1, w - 1), w);
      o[split_pos(i, cw)] = 0.25f * (r0[q0] + r0[q1] + r1[q0] + r1[q1]);
    }
  }
}

void transfer_taps(int w, int h, TransferTaps& t) {
  t.tx = taps(w, (w + 1) / 2, true);
  t.gx = invert_taps(t.tx, (w + 1) / 2);
  t.ty = taps(h, (h + 1) / 2, false);
}

// c = Pᵀ f / 4 (P: bilinear prolongation from the coarser level).
void restrict_transpose(const TransferTaps& L, Field& tmp, const Field& f, Field& c) {
  const int w = f.width(), h = f.height(), cw = tmp.width(), ch = (h + 1) / 2;
  // Coarse column i (natural) gathers the fine columns 2i-1..2i+2 with weights ¼ ¾ ¾ ¼; away
  // from the borders (1 <= i <= (w-3)/2) that is written out, in the gather's order (fine
  // positions increasing: even columns 2i, 2i+2, then odd 2i-1, 2i+1), so the sums are the
  // same floats, and the loops over even and odd i vectorise. The border columns gather.
  const int ne = (w + 1) / 2, cne = (cw + 1) / 2, lo = 1, hi = (w - 3) / 2;
  const int je0 = (lo + 1) / 2, je1 = hi >= 0 ? hi / 2 + 1 : 0;  // even i = 2j interior
  const int jo0 = 0, jo1 = hi >= 1 ? (hi - 1) / 2 + 1 : 0;       // odd i = 2j + 1 interior
  solver_rows(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* __restrict in = f.row(y);
      const float* __restrict od = in + ne;
      float* __restrict t = tmp.row(y);
      const auto gather = [&](int i) {
        const int p = split_pos(i, cw);
        const TransferGather& g = L.gx[std::size_t(p)];
        float sum = 0.0f;
        for (int k = 0; k < g.n; ++k) sum += g.w[k] * in[g.q[k]];
        t[p] = sum;
      };
      // Only the border columns (i < lo, i > hi): a loop over every column that skipped the
      // interior cost as much as the rest of the restriction.
      for (int i = 0; i < std::min(lo, cw); ++i) gather(i);
      for (int i = std::max(hi + 1, lo); i < cw; ++i) gather(i);
      for (int j = je0; j < je1; ++j) {
        const int i = 2 * j;
        t[j] = 0.75f * in[i] + 0.25f * in[i + 1] + 0.25f * od[i - 1] + 0.75f * od[i];
      }
      for (int j = jo0; j < jo1; ++j) {
        const int i = 2 * j + 1;
        t[cne + j] = 0.75f * in[i] + 0.25f * in[i + 1] + 0.25f * od[i - 1] + 0.75f * od[i];
      }
    }
  });
  solver_rows(0, ch, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      float* o = c.row(j);
      std::fill(o, o + cw, 0.0f);
      for (int y = std::max(2 * j - 1, 0); y <= std::min(2 * j + 2, h - 1); ++y) {
        const TransferTap& k = L.ty[std::size_t(y)];
        const float wy = 0.25f * ((k.i0 == j ? k.w0 : 0.0f) + (k.i1 == j ? k.w1 : 0.0f));
        if (wy == 0.0f) continue;
        const float* t = tmp.row(y);
        for (int i = 0; i < cw; ++i) o[i] += wy * t[i];
      }
    }
  });
}

// fine += P coarse.
void prolong_add(const TransferTaps& L, const Field& coarse, Field& fine) {
  const int w = fine.width(), cw = coarse.width();
  solver_rows(0, fine.height(), [&](int y0, int y1) {
    std::vector<float> row(static_cast<std::size_t>(cw));
    for (int y = y0; y < y1; ++y) {
      const TransferTap& k = L.ty[std::size_t(y)];
      const float *c0 = coarse.row(k.i0), *c1 = coarse.row(k.i1);
      for (int i = 0; i < cw; ++i) row[std::size_t(i)] = k.w0 * c0[i] + k.w1 * c1[i];
      add_prolonged_row(L.tx, row.data(), cw, fine.row(y), w);
    }
  });
}

}  // namespace wc
