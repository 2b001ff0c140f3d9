// Multi-layer optimisation (thesis Section 3.4, eqs. 3.43-3.45; method.md):
//   target_0(t) = h_SFS(t); for layer i: velocities (u_i, v_i)(t) from target_i by the
//   mass-conserving flow, rebuilt heights rec_i(t) from them (eq. 3.40), residual
//   target_i - rec_i, halved -> target_{i+1}. The result sums the layers brought back to full
//   resolution: h = Σ rec_i (3.43), u = Σ 2^i u_i, v = Σ 2^i v_i (3.44-3.45; a velocity in
//   pixels per frame of a level 2^i times coarser is 2^i times larger in full-resolution
//   pixels). The pyramid stops when a layer no longer lowers the mean ED (eq. 3.46) of the
//   summed heights to the SFS heights (the thesis: "until the residual surfaces begin to
//   increase"), at max_layers, or when a level would be smaller than min_side.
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
#include "core/parallel.h"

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

// a += s * b.
void add_scaled(Field& a, const Field& b, float s) {
  for (std::size_t i = 0; i < a.size(); ++i) a.data()[i] += s * b.data()[i];
}

// Eq. 3.46 for the heights a + b (the sum add_scaled forms), without forming it.
double height_error_of_sum(const Field& sfs, const Field& a, const Field& b) {
  double sum = 0;
  for (std::size_t i = 0; i < sfs.size(); ++i)
    sum += std::abs(double(sfs.data()[i]) - double(a.data()[i] + 1.0f * b.data()[i]));
  return sum / double(sfs.size());
}

Field difference(const Field& a, const Field& b) {
  Field d(a.width(), a.height());
  for (std::size_t i = 0; i < a.size(); ++i) d.data()[i] = a.data()[i] - b.data()[i];
  return d;
}

// Field f of level `level` brought to level 0 through the pyramid's sizes.
Field to_full(Field f, int level, const std::vector<std::pair<int, int>>& sizes) {
  for (int l = level; l > 0; --l)
    f = upsample(f, sizes[std::size_t(l - 1)].first, sizes[std::size_t(l - 1)].second);
  return f;
}

}  // namespace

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
  parallel_for(
      0, runs,
      [&](int r0, int r1) {
        for (int r = r0; r < r1; ++r)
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
      },
      1);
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
  if ((w + 1) / 2 != coarse.width() || (h + 1) / 2 != coarse.height())
    throw Error("multilayer: cannot upsample " + std::to_string(coarse.width()) + "x" +
                std::to_string(coarse.height()) + " to " + std::to_string(w) + "x" +
                std::to_string(h));
  // Separable, with the taps of Field::sample (clamped, x0 = floor, fx = x - x0) computed once
  // per column and row: the rows are interpolated first and then combined, the same float
  // operations in the same order as coarse.sample(x/2 - 1/4, y/2 - 1/4).
  struct Tap {
    int i0, i1;
    float f;
  };
  const auto taps = [](int fine, int n) {
    std::vector<Tap> t(static_cast<std::size_t>(fine));
    for (int i = 0; i < fine; ++i) {
      const float c = std::clamp(0.5f * float(i) - 0.25f, 0.0f, float(n - 1));
      const int i0 = std::min(int(c), n - 1);
      t[std::size_t(i)] = {i0, std::min(i0 + 1, n - 1), c - float(i0)};
    }
    return t;
  };
  const std::vector<Tap> tx = taps(w, coarse.width()), ty = taps(h, coarse.height());
  Field f(w, h);
  parallel_for(0, h, [&](int y0, int y1) {
    std::vector<float> a(static_cast<std::size_t>(w)), b(static_cast<std::size_t>(w));
    for (int y = y0; y < y1; ++y) {
      const Tap& k = ty[std::size_t(y)];
      const float *c0 = coarse.row(k.i0), *c1 = coarse.row(k.i1);
      for (int x = 0; x < w; ++x) {
        const Tap& t = tx[std::size_t(x)];
        a[std::size_t(x)] = c0[t.i0] * (1 - t.f) + c0[t.i1] * t.f;
        b[std::size_t(x)] = c1[t.i0] * (1 - t.f) + c1[t.i1] * t.f;
      }
      float* o = f.row(y);
      for (int x = 0; x < w; ++x) o[x] = a[std::size_t(x)] * (1 - k.f) + b[std::size_t(x)] * k.f;
    }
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
  for (int layer = 0; layer < ml.max_layers; ++layer) {
    LayerFlow L =
        solve_layer(layer == 0 ? sfs : target, {}, params, layer == 0 ? progress : nullptr);
    // The candidate sum with this layer, at full resolution: its mean ED first.
    const float scale = std::ldexp(1.0f, layer);
    double ed = 0;
    for (std::size_t t = 1; t < frames; ++t) {
      if (layer == 0) {
        ed += height_error(sfs[t], L.rebuilt[t]);
      } else {
        ed += height_error_of_sum(sfs[t], r.height[t], to_full(L.rebuilt[t], layer, sizes));
      }
    }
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
      for (std::size_t t = 0; t < frames; ++t)
        target[t] = halve(difference(layer == 0 ? sfs[t] : target[t], L.rebuilt[t]));
    }
    if (layer == 0) {
      r.height = std::move(L.rebuilt);
      r.u = std::move(L.u);
      r.v = std::move(L.v);
    } else {
      for (std::size_t t = 0; t < frames; ++t) {
        add_scaled(r.height[t], to_full(std::move(L.rebuilt[t]), layer, sizes), 1.0f);
        if (t + 1 < frames) {
          add_scaled(r.u[t], to_full(std::move(L.u[t]), layer, sizes), scale);
          add_scaled(r.v[t], to_full(std::move(L.v[t]), layer, sizes), scale);
        }
      }
    }
    if (last) break;
    sizes.emplace_back(nw, nh);
  }
  return r;
}

}  // namespace wc
