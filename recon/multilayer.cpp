// Multi-layer optimisation (thesis Section 3.4, eqs. 3.43-3.45; method.md):
//   target_0(t) = h_SFS(t); for layer i: velocities (u_i, v_i)(t) from target_i by the
//   mass-conserving flow, rebuilt heights rec_i(t) from them (eq. 3.40), residual
//   target_i - rec_i, halved -> target_{i+1}. The result brings the layers back to full
//   resolution: h = Σ rec_i (3.43); the velocity from X_i = 2^i up(u_i) (a velocity in pixels per
//   frame of a level 2^i times coarser is 2^i times larger in full-resolution pixels): the
//   transport velocity Σ c_i X_i / Σ c_i, c_i = 16^-i (default; multilayer.h, issue 13), or the
//   thesis's sum Σ X_i (3.44-3.45, LayerVelocity::Sum). The pyramid stops when a layer no longer
//   lowers the mean ED (eq. 3.46) of the summed heights to the SFS heights (the thesis: "until the
//   residual surfaces begin to increase"), at max_layers, or when a level would be smaller than
//   min_side.
// Residual layers: their heights are small offsets (residuals) and they are treated like any
// height field, depth d = H0 + rec_i (docs/recon_mass.md), so their continuity equation is
// linearised about the base depth H0; rec_i(1) = target_i(1), which is 0 for i >= 1 as every
// layer rebuilds its first frame exactly.
#include "recon/multilayer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/field_buffer.h"
#include "core/parallel.h"
#include "recon/solve_rows.h"

namespace wc {

namespace {

void check_clip(const std::vector<Field>& frames, const char* what) {
  if (frames.size() < 2)
    throw Error(std::string("mass flow: ") + what + ": at least 2 frames are needed, got " +
                std::to_string(frames.size()));
  for (std::size_t t = 0; t < frames.size(); ++t)
    if (frames[t].empty() || !frames[t].same_size(frames[0]))
      throw Error(std::string("mass flow: ") + what + ": frame " + std::to_string(t + 1) +
                  " is empty or differs in size from frame 1");
}

}  // namespace

// halve(a - b) without forming the difference: the same float operations (each 2x2 cell
// averages the four differences in the same order).
Field halve_difference(const Field& a, const Field& b) {
  Field c;
  halve_difference(a, b, c);
  return c;
}

void halve_difference(const Field& a, const Field& b, Field& c) {
  const int w = a.width(), h = a.height(), cw = (w + 1) / 2, ch = (h + 1) / 2;
  ensure_size(c, cw, ch);  // every cell is written below
  for (int j = 0; j < ch; ++j) {
    const int y0 = 2 * j, y1 = std::min(2 * j + 1, h - 1);
    const float *a0 = a.row(y0), *a1 = a.row(y1), *b0 = b.row(y0), *b1 = b.row(y1);
    for (int i = 0; i < cw; ++i) {
      const int x0 = 2 * i, x1 = std::min(2 * i + 1, w - 1);
      c(i, j) =
          0.25f * ((a0[x0] - b0[x0]) + (a0[x1] - b0[x1]) + (a1[x0] - b1[x0]) + (a1[x1] - b1[x1]));
    }
  }
}

namespace {

// Bilinear taps of Field::sample (clamped, x0 = floor, fx = x - x0) from a fine axis of
// `fine` samples onto a coarse one of n cells (coordinate i/2 - 1/4).
struct Tap {
  int i0, i1;
  float f;
};
std::vector<Tap> axis_taps(int fine, int n) {
  std::vector<Tap> t(static_cast<std::size_t>(fine));
  for (int i = 0; i < fine; ++i) {
    const float c = std::clamp(0.5f * float(i) - 0.25f, 0.0f, float(n - 1));
    const int i0 = std::min(int(c), n - 1);
    t[std::size_t(i)] = {i0, std::min(i0 + 1, n - 1), c - float(i0)};
  }
  return t;
}

// The taps of upsample(coarse, w, h) along both axes, built once and shared by the threads.
struct UpsampleTaps {
  std::vector<Tap> x, y;
};
UpsampleTaps upsample_taps(const Field& coarse, int w, int h) {
  if ((w + 1) / 2 != coarse.width() || (h + 1) / 2 != coarse.height())
    throw Error("multilayer: cannot upsample " + size_text(coarse) + " to " + size_text(w, h));
  return {axis_taps(w, coarse.width()), axis_taps(h, coarse.height())};
}

// One coarse row interpolated along x onto the fine axis: a[x] = c[i0] (1 - f) + c[i1] f with
// the taps of axis_taps. Inside, the taps follow the pattern of the half-pixel grid (x = 2j:
// c[j - 1] and c[j] with weights 0.25 and 0.75; x = 2j + 1: c[j] and c[j + 1] with 0.75 and
// 0.25, the same floats as 1 - f and f), computed without reading the taps, which lets the
// loop vectorise; the clamped ends go through the taps.
void interpolate_row(const float* __restrict c, const std::vector<Tap>& tx, int n,
                     float* __restrict a) {
  const int w = int(tx.size());
  const auto by_taps = [&](int x) {
    const Tap& t = tx[std::size_t(x)];
    a[x] = c[t.i0] * (1 - t.f) + c[t.i1] * t.f;
  };
  // The pattern holds for 1 <= x <= 2n - 2 (x < w): j from 1 to n - 2 gives both x = 2j and
  // 2j + 1; x = 1 and x = 2n - 2 are the taps' own.
  if (n < 3 || w < 2 * n - 1) {
    for (int x = 0; x < w; ++x) by_taps(x);
    return;
  }
  by_taps(0);
  by_taps(1);
  for (int j = 1; j <= n - 2; ++j) {
    a[2 * j] = c[j - 1] * 0.25f + c[j] * 0.75f;
    a[2 * j + 1] = c[j] * 0.75f + c[j + 1] * 0.25f;
  }
  for (int x = 2 * n - 2; x < w; ++x) by_taps(x);
}

// The rows of upsample(coarse, w, h), one at a time: separable, the rows interpolated first
// and then combined, the same float operations in the same order as
// coarse.sample(x/2 - 1/4, y/2 - 1/4). Each coarse row's interpolation is kept for the next
// output rows that read it (rows in order read each about four times). One per thread (it
// holds two rows of scratch).
class RowUpsampler {
 public:
  RowUpsampler(const Field& coarse, const UpsampleTaps& taps)
      : coarse_(coarse),
        taps_(taps),
        rows_{std::vector<float>(taps.x.size()), std::vector<float>(taps.x.size())} {}
  void row(int y, float* o) {
    const int w = int(taps_.x.size());
    const Tap& k = taps_.y[std::size_t(y)];
    const int s0 = slot(k.i0, -1);
    const float* __restrict a = rows_[s0].data();
    const float* __restrict b = rows_[slot(k.i1, s0)].data();
    float* __restrict out = o;
    const float k0 = 1 - k.f, k1 = k.f;
    for (int x = 0; x < w; ++x) out[x] = a[x] * k0 + b[x] * k1;
  }

 private:
  // The slot holding coarse row j interpolated, filled when it does not; never `keep`.
  int slot(int j, int keep) {
    for (int s = 0; s < 2; ++s)
      if (row_of_[s] == j) return s;
    const int s = keep == 0 ? 1 : keep == 1 ? 0 : row_of_[0] < row_of_[1] ? 0 : 1;
    interpolate_row(coarse_.row(j), taps_.x, coarse_.width(), rows_[s].data());
    row_of_[s] = j;
    return s;
  }

  const Field& coarse_;
  const UpsampleTaps& taps_;
  std::vector<float> rows_[2];
  int row_of_[2] = {-1, -1};
};

// Field f of level `level` >= 1 brought to level 0 through the pyramid's sizes, handed to
// fn(y, row) one full-resolution row at a time, in row order: the intermediate levels (a
// quarter of the size and less) are formed, the full-resolution field is not (it would be a
// fresh frame-sized buffer per frame, field and layer).
template <class Fn>
void for_full_rows(const Field& f, int level, const std::vector<std::pair<int, int>>& sizes,
                   Fn&& fn) {
  Field mid;
  const Field* src = &f;
  for (int l = level; l > 1; --l) {
    mid = upsample(*src, sizes[std::size_t(l - 1)].first, sizes[std::size_t(l - 1)].second);
    src = &mid;
  }
  const int w = sizes[0].first, h = sizes[0].second;
  const UpsampleTaps taps = upsample_taps(*src, w, h);
  RowUpsampler up(*src, taps);
  std::vector<float> row(static_cast<std::size_t>(w));
  for (int y = 0; y < h; ++y) {
    up.row(y, row.data());
    fn(y, row.data());
  }
}

}  // namespace

// Eq. 3.46 for the heights a + up(b) (b at `level`), without forming either: the same sum in
// the same order as height_error(sfs, a + up(b)).
double height_error_of_sum(const Field& sfs, const Field& a, const Field& b, int level,
                           const std::vector<std::pair<int, int>>& sizes) {
  double sum = 0;
  const int w = sfs.width();
  for_full_rows(b, level, sizes, [&](int y, const float* r) {
    const float *s = sfs.row(y), *p = a.row(y);
    for (int x = 0; x < w; ++x) sum += std::abs(double(s[x]) - double(p[x] + 1.0f * r[x]));
  });
  return sum / double(sfs.size());
}

// a = k * a + s * up(b) (b at `level`); k = 1 is a += s * up(b) exactly.
void add_scaled_full(Field& a, float k, const Field& b, float s, int level,
                     const std::vector<std::pair<int, int>>& sizes) {
  const int w = a.width();
  for_full_rows(b, level, sizes, [&](int y, const float* r) {
    float* o = a.row(y);
    for (int x = 0; x < w; ++x) o[x] = k * o[x] + s * r[x];
  });
}

double add_full_and_error(const Field& sfs, Field& a, const Field& b, int level,
                          const std::vector<std::pair<int, int>>& sizes) {
  double sum = 0;
  const int w = sfs.width();
  for_full_rows(b, level, sizes, [&](int y, const float* r) {
    const float* s = sfs.row(y);
    float* o = a.row(y);
    for (int x = 0; x < w; ++x) {
      o[x] = o[x] + 1.0f * r[x];
      sum += std::abs(double(s[x]) - double(o[x]));
    }
  });
  return sum / double(sfs.size());
}

LayerFlow solve_layer(const std::vector<Field>& target, const std::vector<Field>& brightness,
                      const MassFlowParams& params, const std::function<void(int)>& progress) {
  check_clip(target, "heights");
  if (params.brightness) {
    check_clip(brightness, "brightness");
    if (brightness.size() != target.size() || !brightness[0].same_size(target[0]))
      throw Error("mass flow: the brightness frames do not match the height frames (" +
                  std::to_string(brightness.size()) + " vs " + std::to_string(target.size()) +
                  " frames)");
  }
  const int pairs = int(target.size()) - 1;
  // The pairs are cut into runs, each run warm-started along itself (a pair starts from the
  // previous pair's velocity) and cold-started (zero velocity) at its first pair, and the runs
  // are solved in parallel: at 352x288 one frame is too small to keep two cores busy with
  // row-parallel sweeps alone. Warm starts reach the same minimiser; they pay for the thesis's
  // slow Jacobi iteration, but not for the fast solver: on the boiling pot a warm-started pair
  // took more multigrid work than a cold one (basic: 36 fine-level work units against 31;
  // multilayer layers 1-4: 31/26/26/21 against 26/21/16/6; docs/recon.md, speed), the velocity
  // of boiling water changes too much between frames. So the fast solver cold-starts every
  // pair (runs of 1). The runs do not depend on the thread count, so neither does the result.
  const int run = params.solver == FlowSolverKind::Jacobi ? 16 : 1;
  const int runs = (pairs + run - 1) / run;
  std::vector<FlowResult> flow(static_cast<std::size_t>(pairs));
  std::mutex progress_mutex;
  int done = 0;
  const Field none;
  solve_units(runs, [&](int r) {
    for (int t = r * run; t < std::min(pairs, (r + 1) * run); ++t) {
      const std::size_t k = std::size_t(t);
      const Field& e0 = params.brightness ? brightness[k] : none;
      const Field& e1 = params.brightness ? brightness[k + 1] : none;
      const FlowResult* warm = t % run ? &flow[k - 1] : nullptr;
      flow[k] = solve_mass_flow(e0, e1, target[k], target[k + 1], params, warm);
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done);
      }
    }
  });
  LayerFlow L;
  L.rebuilt.reserve(target.size());
  L.rebuilt.push_back(target[0]);
  for (FlowResult& f : flow) {
    L.rebuilt.push_back(rebuild_height_step(L.rebuilt.back(), f.u, f.v, params));
    L.iterations.push_back(f.iterations);
    L.u.push_back(std::move(f.u));
    L.v.push_back(std::move(f.v));
  }
  return L;
}

Field halve(const Field& f) {
  const int w = f.width(), h = f.height(), cw = (w + 1) / 2, ch = (h + 1) / 2;
  Field c(cw, ch);
  for (int j = 0; j < ch; ++j) {
    const float *r0 = f.row(2 * j), *r1 = f.row(std::min(2 * j + 1, h - 1));
    for (int i = 0; i < cw; ++i) {
      const int x0 = 2 * i, x1 = std::min(2 * i + 1, w - 1);
      c(i, j) = 0.25f * (r0[x0] + r0[x1] + r1[x0] + r1[x1]);
    }
  }
  return c;
}

Field upsample(const Field& coarse, int w, int h) {
  const UpsampleTaps taps = upsample_taps(coarse, w, h);  // validates the sizes
  Field f(w, h);
  parallel_for(0, h, [&](int y0, int y1) {
    RowUpsampler up(coarse, taps);
    for (int y = y0; y < y1; ++y) up.row(y, f.row(y));
  });
  return f;
}

MultilayerResult multilayer_flow(const std::vector<Field>& sfs, const MassFlowParams& params,
                                 const MultilayerParams& ml,
                                 const std::function<void(int)>& progress) {
  check_clip(sfs, "heights");
  if (ml.max_layers < 1 || ml.min_side < 1)
    throw Error("multilayer: max_layers and min_side must be at least 1");
  const std::size_t frames = sfs.size();
  const int w = sfs[0].width(), h = sfs[0].height();
  std::vector<std::pair<int, int>> sizes{{w, h}};
  // Memory: the sums are layer 0's own fields (moved, not copied), a candidate layer is judged
  // one frame at a time (one temporary height frame), and the next level's targets are the
  // halved residuals (a quarter of the size): with 250 frames at 352x288 this keeps the peak
  // at about one layer's heights and velocities beyond the clip (docs/recon.md).
  MultilayerResult r;
  std::vector<Field> target;  // level >= 1: the halved residuals (level 0 reads sfs)
  double best = std::numeric_limits<double>::infinity();
  double weight_sum = 0;  // Σ c_i over the layers kept (LayerVelocity::Transport)
  for (int layer = 0; layer < ml.max_layers; ++layer) {
    LayerFlow L;
    try {
      L = solve_layer(layer == 0 ? sfs : target, {}, params, layer == 0 ? progress : nullptr);
    } catch (const Error&) {
      // A residual layer whose solver breaks down (a degenerate system: met on the 1280x720
      // pot looped to 600 frames) cannot lower the ED: the pyramid ends with the layers before
      // it. The image's own layer must solve.
      if (layer == 0) throw;
      break;
    }
    // The candidate sum with this layer, at full resolution: its mean ED first.
    const float scale = std::ldexp(1.0f, layer);
    // Frames in parallel, each one's sum in index order, added up in frame order: the same
    // value whatever the thread count.
    std::vector<double> ed_t(frames, 0.0);
    parallel_for(
        1, int(frames),
        [&](int t0, int t1) {
          for (int t = t0; t < t1; ++t) {
            const std::size_t k = std::size_t(t);
            ed_t[k] = layer == 0
                          ? height_error(sfs[k], L.rebuilt[k])
                          : height_error_of_sum(sfs[k], r.height[k], L.rebuilt[k], layer, sizes);
          }
        },
        1);
    double ed = 0;
    for (std::size_t t = 1; t < frames; ++t) ed += ed_t[t];
    ed /= double(frames - 1);
    r.residual.push_back(ed);
    if (layer > 0 && !(ed < best)) break;  // the residual stopped shrinking: drop this layer
    best = ed;
    r.iterations.push_back(L.iterations);
    r.layers = layer + 1;
    // The next level's targets: the residual surfaces halved (before this layer's fields are
    // moved into the sums).
    const int nw = (sizes.back().first + 1) / 2, nh = (sizes.back().second + 1) / 2;
    const bool last = std::min(nw, nh) < ml.min_side || layer + 1 == ml.max_layers;
    if (!last) {
      target.resize(frames);
      parallel_for(
          0, int(frames),
          [&](int t0, int t1) {
            for (int t = t0; t < t1; ++t) {
              const std::size_t k = std::size_t(t);
              target[k] = halve_difference(layer == 0 ? sfs[k] : target[k], L.rebuilt[k]);
            }
          },
          1);
    }
    // The velocity update U = k U + s up(u_i): Sum adds 2^i up(u_i) (eqs. 3.44-3.45); Transport
    // keeps the weighted mean Σ c_i 2^i up(u_i) / Σ c_i, c_i = 16^-i (multilayer.h).
    const double c = std::ldexp(1.0, -4 * layer);
    const float keep =
        ml.velocity == LayerVelocity::Sum ? 1.0f : float(weight_sum / (weight_sum + c));
    const float s =
        ml.velocity == LayerVelocity::Sum ? scale : float(c * double(scale) / (weight_sum + c));
    weight_sum += c;
    if (layer == 0) {
      r.height = std::move(L.rebuilt);
      r.u = std::move(L.u);
      r.v = std::move(L.v);
    } else {
      parallel_for(
          0, int(frames),
          [&](int t0, int t1) {
            for (int t = t0; t < t1; ++t) {
              const std::size_t k = std::size_t(t);
              add_scaled_full(r.height[k], 1.0f, L.rebuilt[k], 1.0f, layer, sizes);
              L.rebuilt[k] = Field();
              if (k + 1 < frames) {
                add_scaled_full(r.u[k], keep, L.u[k], s, layer, sizes);
                add_scaled_full(r.v[k], keep, L.v[k], s, layer, sizes);
                L.u[k] = Field();
                L.v[k] = Field();
              }
            }
          },
          1);
    }
    if (last) break;
    sizes.emplace_back(nw, nh);
  }
  return r;
}

}  // namespace wc
