// Velocities over a sliding window of frames (velocity_stream.h): the per-frame work of
// recon/velocity_clip.cpp and recon/multilayer.cpp (solve_layer, multilayer_flow) cut into
// windows of W frame pairs. Per window and level: the pairs solved in parallel, each on one
// thread (recon/solve_rows.h; as solve_layer does over the clip), the heights rebuilt in order
// (eq. 3.40), the next level's targets halve(target - rebuilt); then per frame the ED (eq. 3.46) of
// every partial sum of the levels, as multilayer_flow judges its candidate layers.
#include "recon/velocity_stream.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/parallel.h"
#include "recon/horn_schunck.h"
#include "recon/nakajima.h"
#include "recon/solve_rows.h"

namespace wc {

namespace {

bool is_multilayer(ReconMethod m) {
  return m == ReconMethod::Multilayer || m == ReconMethod::MultilayerSum;
}

bool is_baseline(ReconMethod m) {
  return m == ReconMethod::HornSchunck || m == ReconMethod::Nakajima;
}

bool reads_brightness(ReconMethod m) {
  return m == ReconMethod::Basic || is_baseline(m);
}

Json iterations_json(const std::vector<int>& it) {
  Json a = Json::array();
  for (int n : it) a.push_back(n);
  return a;
}

// One level's pairs [a, a + n) of the window: targets tgt[0..n], brightness e[0..n] (empty
// unless read). Runs of `run` pairs are warm-started along themselves (Jacobi), as
// solve_layer cuts them: from global pair numbers, so the window (a multiple of 16) never
// cuts one.
void solve_pairs(const std::vector<Field>& tgt, const std::vector<Field>& e, int a,
                 ReconMethod method, const MassFlowParams& p,
                 const std::function<void(int)>& pair_done, std::vector<FlowResult>& flow) {
  const int n = int(tgt.size()) - 1;
  const int run = p.solver == FlowSolverKind::Jacobi ? 16 : 1;
  if (a % run) throw Error("internal: velocity window starts inside a warm-started run");
  flow.resize(static_cast<std::size_t>(n));  // the last window's fields are reused
  const int units = (n + run - 1) / run;
  const Field none;
  HornSchunckParams hs;
  hs.scales = 1;  // the original single-scale method of Horn & Schunck (1981)
  hs.warps = 1;
  const NakajimaParams nk;
  solve_units(units, [&](int r) {
    for (int k = r * run; k < std::min(n, (r + 1) * run); ++k) {
      const std::size_t i = std::size_t(k);
      if (is_baseline(method)) {
        FlowField f = method == ReconMethod::HornSchunck ? horn_schunck(e[i], e[i + 1], hs)
                                                         : nakajima_flow(e[i], e[i + 1], nk);
        flow[i].u = std::move(f.u);
        flow[i].v = std::move(f.v);
        flow[i].iterations = 0;
      } else {
        const Field& e0 = p.brightness ? e[i] : none;
        const Field& e1 = p.brightness ? e[i + 1] : none;
        const FlowResult* warm = k % run ? &flow[i - 1] : nullptr;
        solve_mass_flow(e0, e1, tgt[i], tgt[i + 1], p, warm, flow[i]);
      }
      pair_done(k);
    }
  });
}

// Eq. 3.40 along a window's pairs while they are solved: frame k+1 is rebuilt from frame k and
// pair k's velocity as soon as both exist, by whichever thread has just solved a pair (one at a
// time: the chain is sequential), so no core waits for the whole chain after the last pair.
// The same rebuilds in the same order as a loop after the solves.
class RebuildChain {
 public:
  RebuildChain(std::vector<Field>& reb, const std::vector<FlowResult>& flow,
               const MassFlowParams& p)
      : reb_(reb), flow_(flow), p_(p), solved_(reb.size() - 1, 0) {}
  // Pair k is solved (its velocity is final).
  void solved(int k) {
    std::unique_lock<std::mutex> lock(mutex_);
    solved_[std::size_t(k)] = 1;
    if (busy_) return;  // the thread advancing the chain sees pair k when it gets there
    busy_ = true;
    while (!error_ && next_ < solved_.size() && solved_[next_]) {
      const std::size_t j = next_;
      lock.unlock();
      try {
        rebuild_height_step(reb_[j], flow_[j].u, flow_[j].v, p_, reb_[j + 1]);
      } catch (...) {
        lock.lock();
        error_ = std::current_exception();  // rethrown by finish(), not taken for the solver's
        break;
      }
      lock.lock();
      ++next_;
    }
    busy_ = false;
  }
  // After the pairs: the rebuild's own error, if any; every frame rebuilt.
  void finish() const {
    if (error_) std::rethrow_exception(error_);
    if (next_ != solved_.size()) throw Error("internal: heights not rebuilt for every pair");
  }

 private:
  std::vector<Field>& reb_;
  const std::vector<FlowResult>& flow_;
  const MassFlowParams& p_;
  std::mutex mutex_;
  std::vector<char> solved_;
  std::size_t next_ = 0;
  bool busy_ = false;
  std::exception_ptr error_;
};

}  // namespace

std::vector<std::pair<int, int>> velocity_levels(ReconMethod method, int w, int h,
                                                 const MultilayerParams& ml) {
  std::vector<std::pair<int, int>> sizes{{w, h}};
  if (!is_multilayer(method)) return sizes;
  if (ml.max_layers < 1 || ml.min_side < 1)
    throw Error("multilayer: max_layers and min_side must be at least 1");
  for (int layer = 0; layer + 1 < ml.max_layers; ++layer) {
    const int nw = (sizes.back().first + 1) / 2, nh = (sizes.back().second + 1) / 2;
    if (std::min(nw, nh) < ml.min_side) break;
    sizes.emplace_back(nw, nh);
  }
  return sizes;
}

void stream_velocities(const VelocityInput& in, ReconMethod method, const MassFlowParams& params,
                       VelocityState& st, const VelocitySink& sink, int window,
                       const std::function<void(int)>& progress) {
  const int T = in.frames;
  if (T < 2)
    throw Error("velocity reconstruction needs at least 2 frames, got " + std::to_string(T));
  // The method decides the terms (as reconstruct_velocities does).
  MassFlowParams p = params;
  p.brightness = method == ReconMethod::Basic;
  p.advection = method == ReconMethod::Advection || is_multilayer(method);
  const bool bright = reads_brightness(method);
  const int W = std::max(16, (window + 15) / 16 * 16);

  Field first;
  in.sfs(std::min(st.next, T - 1), first);
  const std::vector<std::pair<int, int>> sizes =
      velocity_levels(method, first.width(), first.height());
  const int L = int(sizes.size());
  if (st.next == 0) {
    st.ed.assign(std::size_t(L), std::vector<double>(std::size_t(T), 0.0));
    st.iterations.assign(std::size_t(L), std::vector<int>(std::size_t(T - 1), 0));
    st.rebuilt.clear();
  } else if (int(st.ed.size()) != L || int(st.rebuilt.size()) != L || int(st.ed[0].size()) != T ||
             st.next % W) {
    throw Error("internal: velocity state does not match the clip");
  }
  if (st.next >= T) return;
  // The carried frame (the window's first): targets and rebuilt heights per level.
  std::vector<Field> carry_target(static_cast<std::size_t>(L));
  carry_target[0] = std::move(first);
  if (st.next == 0) st.rebuilt.assign(std::size_t(L), Field());
  for (int i = 0; i < L; ++i) {
    const std::size_t li = std::size_t(i);
    if (st.next == 0) st.rebuilt[li] = carry_target[li];  // every level rebuilds frame 1 exactly
    if (i + 1 < L) carry_target[li + 1] = halve_difference(carry_target[li], st.rebuilt[li]);
  }
  Field carry_e;
  if (bright) in.brightness(st.next, carry_e);

  std::mutex progress_mutex;
  int pairs_done = st.next;
  const std::function<void()> pair_done = [&] {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++pairs_done);
  };
  // The window's frames, kept from one window to the next: every field is overwritten in
  // place (fresh pages cost a fault and the kernel's zeroing each), but the carried frame,
  // moved in and out (a swap would keep a stale frame per level beside the window), each
  // moved-from field reset to empty (a moved-from Field keeps its size, not its storage).
  std::vector<std::vector<Field>> tgt(static_cast<std::size_t>(L)), reb(tgt.size());
  std::vector<std::vector<FlowResult>> flow(tgt.size());
  std::vector<Field> e;
  while (st.next < T) {
    const int a = st.next, b = std::min(a + W, T - 1), n = b - a;
    const std::size_t nn = std::size_t(n);
    tgt[0].resize(nn + 1);
    tgt[0][0] = std::exchange(carry_target[0], Field());
    if (bright) {
      e.resize(nn + 1);
      e[0] = std::exchange(carry_e, Field());
    }
    parallel_for(
        1, n + 1,
        [&](int k0, int k1) {
          for (int k = k0; k < k1; ++k) {
            in.sfs(a + k, tgt[0][std::size_t(k)]);
            if (bright) in.brightness(a + k, e[std::size_t(k)]);
          }
        },
        1);
    int active = st.failed_level < 0 ? L : st.failed_level;
    for (int i = 0; i < active; ++i) {
      const std::size_t li = std::size_t(i);
      if (i > 0) {
        tgt[li].resize(nn + 1);
        tgt[li][0] = std::exchange(carry_target[li], Field());
        parallel_for(
            1, n + 1,
            [&](int k0, int k1) {
              for (int k = k0; k < k1; ++k) {
                const std::size_t kk = std::size_t(k);
                halve_difference(tgt[li - 1][kk], reb[li - 1][kk], tgt[li][kk]);
              }
            },
            1);
      }
      reb[li].resize(nn + 1);
      reb[li][0] = st.rebuilt[li];  // a copy: the state stays whole until the window is done
      RebuildChain chain(reb[li], flow[li], p);
      try {
        solve_pairs(
            tgt[li], e, a, method, p,
            [&](int k) {
              chain.solved(k);
              if (i == 0) pair_done();
            },
            flow[li]);
      } catch (const Error& err) {
        if (i == 0) throw;
        st.failed_level = active = i;
        st.failed_what = err.what();
        break;
      }
      chain.finish();
      for (std::size_t k = 0; k < nn; ++k)
        st.iterations[li][std::size_t(a) + k] = flow[li][k].iterations;
    }
    // ED of every partial sum of the levels, frames a+1..b; a partial sum per chunk of frames
    // (a chunk per thread: no fresh field per frame, and none kept past this pass).
    parallel_for(
        1, n + 1,
        [&](int k0, int k1) {
          Field sum;
          for (int k = k0; k < k1; ++k) {
            const std::size_t kk = std::size_t(k), t = std::size_t(a + k);
            const Field& sfs = tgt[0][kk];
            st.ed[0][t] = height_error(sfs, reb[0][kk]);
            if (L == 1) continue;
            sum = reb[0][kk];
            for (int i = 1; i < active; ++i)  // sum += level i, and its ED, in one pass
              st.ed[std::size_t(i)][t] =
                  add_full_and_error(sfs, sum, reb[std::size_t(i)][kk], i, sizes);
          }
        },
        std::max(1, (n + thread_count() - 1) / thread_count()));
    const bool last = b == T - 1;
    // Levels not solved (after a failure): zeros of their size, never summed.
    std::vector<Field> unused;
    for (int i = active; i < L; ++i)
      unused.emplace_back(sizes[std::size_t(i)].first, sizes[std::size_t(i)].second);
    std::vector<VelocityFrame> out(nn + (last ? 1 : 0));
    for (std::size_t k = 0; k < out.size(); ++k) {
      VelocityFrame& f = out[k];
      f.t = a + int(k);
      f.sfs = &tgt[0][k];
      const std::size_t pair = std::min(k, nn - 1);
      for (int i = 0; i < L; ++i) {
        const std::size_t li = std::size_t(i);
        if (i >= active) {
          const Field* z = &unused[std::size_t(i - active)];
          f.rebuilt.push_back(z), f.u.push_back(z), f.v.push_back(z);
          continue;
        }
        f.rebuilt.push_back(&reb[li][k]);
        f.u.push_back(&flow[li][pair].u);
        f.v.push_back(&flow[li][pair].v);
      }
    }
    if (sink.frames) sink.frames(out);
    for (int i = 0; i < L; ++i) {
      const std::size_t li = std::size_t(i);
      if (i >= active) {  // kept at its size for the checkpoint
        if (st.rebuilt[li].width() != sizes[li].first)
          st.rebuilt[li] = Field(sizes[li].first, sizes[li].second);
        continue;
      }
      carry_target[li] = std::exchange(tgt[li][nn], Field());
      st.rebuilt[li] = reb[li][nn];
    }
    if (bright) carry_e = std::exchange(e[nn], Field());
    st.next = last ? T : b;
    if (sink.checkpoint) sink.checkpoint(st);
    // Only the image's level keeps its fields for the next window: the residual levels' (a
    // third of the window's fields between them) would be held through the next window's
    // image-level solves, beside the solver's largest workspace.
    for (int i = 1; i < L; ++i) {
      const std::size_t li = std::size_t(i);
      tgt[li].clear(), reb[li].clear(), flow[li].clear();
    }
  }
}

LayerChoice choose_layers(const VelocityState& done) {
  LayerChoice c;
  const int L = int(done.ed.size());
  if (L == 0) throw Error("internal: no velocity levels");
  const std::size_t T = done.ed[0].size();
  double best = 0;
  for (int i = 0; i < L; ++i) {
    // A residual layer whose solver broke down cannot lower the ED: the pyramid ends before it
    // (as multilayer_flow stops there).
    if (i == done.failed_level) break;
    double ed = 0;
    for (std::size_t t = 1; t < T; ++t) ed += done.ed[std::size_t(i)][t];
    ed /= double(T - 1);
    c.residual.push_back(ed);
    if (i > 0 && !(ed < best)) break;  // the residual stopped shrinking: drop this layer
    best = ed;
    c.layers = i + 1;
  }
  return c;
}

void combine_levels(const VelocityFrame& f, int layers, LayerVelocity velocity,
                    const std::vector<std::pair<int, int>>& sizes, Field& height, Field& u,
                    Field& v) {
  height = *f.rebuilt[0];
  u = *f.u[0];
  v = *f.v[0];
  double weight_sum = 1.0;  // Σ c_i over the layers so far (c_0 = 1)
  for (int i = 1; i < layers; ++i) {
    const std::size_t li = std::size_t(i);
    const float scale = std::ldexp(1.0f, i);
    const double c = std::ldexp(1.0, -4 * i);
    const float keep = velocity == LayerVelocity::Sum ? 1.0f : float(weight_sum / (weight_sum + c));
    const float s =
        velocity == LayerVelocity::Sum ? scale : float(c * double(scale) / (weight_sum + c));
    weight_sum += c;
    add_scaled_full(height, 1.0f, *f.rebuilt[li], 1.0f, i, sizes);
    add_scaled_full(u, keep, *f.u[li], s, i, sizes);
    add_scaled_full(v, keep, *f.v[li], s, i, sizes);
  }
}

Json velocity_stats(ReconMethod method, const MassFlowParams& params, const VelocityState& done,
                    const LayerChoice& choice, std::vector<double>& ed, double seconds) {
  Json stats = Json::object();
  const int K = choice.layers;
  if (is_multilayer(method)) {
    Json per_layer = Json::array();
    std::vector<int> total(done.iterations[0].size(), 0);
    for (int i = 0; i < K; ++i) {
      const std::vector<int>& it = done.iterations[std::size_t(i)];
      per_layer.push_back(iterations_json(it));
      for (std::size_t t = 0; t < it.size(); ++t) total[t] += it[t];
    }
    stats["layers"] = K;
    stats["residual_per_layer"] = choice.residual;
    if (done.failed_level == K)  // the layer that ended the pyramid, and why
      stats["failed_layer"] = {{"layer", K + 1}, {"error", done.failed_what}};
    stats["sweeps_per_frame_per_layer"] = per_layer;
    stats["sweeps_per_frame"] = iterations_json(total);
  } else {
    stats["layers"] = 1;
    stats["sweeps_per_frame"] = iterations_json(done.iterations[0]);
  }
  ed = done.ed[std::size_t(K - 1)];
  ed[0] = 0.0;
  stats["method"] = recon_method_name(method);
  stats["solver"] = params.solver == FlowSolverKind::Jacobi ? "jacobi" : "fast";
  stats["discretisation"] =
      params.discretisation == FlowDiscretisation::Energy ? "energy" : "thesis";
  stats["mean_ed"] = std::accumulate(ed.begin() + 1, ed.end(), 0.0) / double(ed.size() - 1);
  stats["seconds"] = seconds;
  return stats;
}

}  // namespace wc
