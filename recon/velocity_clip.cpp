// Velocities and rebuilt heights for a whole clip (thesis Sections 3.3-3.4 and 3.6):
//   basic      - brightness + smoothness + mass conservation (eqs. 3.35-3.39), heights by 3.40;
//   advection  - no brightness term, w_z with advection (eq. 3.41), heights by 3.40 with the
//                advection term (semi-Lagrangian);
//   multilayer - the advection method on the residual pyramid (eq. 3.43), one transport
//                velocity for the layers (recon/multilayer.h, LayerVelocity::Transport);
//   multilayer-sum - the same with the layers' velocities summed, eqs. 3.44-3.45 literally;
//   horn-schunck, nakajima - the baselines of Section 3.6 (velocities from the brightness
//                frames only), heights rebuilt by eq. 3.40.
// Heights: frame 1 is the SFS frame, later frames are rebuilt frame by frame; ED (eq. 3.46)
// per frame against the SFS heights. The fast solver starts each frame pair from zero velocity,
// Jacobi from the previous pair's (recon/multilayer.cpp, solve_layer). The velocity of the last
// frame repeats the one before (docs/formats.md).
#include "recon/velocity_clip.h"

#include <numeric>
#include <utility>

#include "core/error.h"
#include "core/progress.h"
#include "recon/horn_schunck.h"
#include "recon/multilayer.h"
#include "recon/nakajima.h"

namespace wc {

namespace {

struct MethodName {
  ReconMethod method;
  const char* name;
};
constexpr MethodName kMethods[] = {{ReconMethod::Basic, "basic"},
                                   {ReconMethod::Advection, "advection"},
                                   {ReconMethod::Multilayer, "multilayer"},
                                   {ReconMethod::MultilayerSum, "multilayer-sum"},
                                   {ReconMethod::HornSchunck, "horn-schunck"},
                                   {ReconMethod::Nakajima, "nakajima"}};

void check_inputs(const std::vector<Field>& sfs, const std::vector<Field>& brightness,
                  bool needs_brightness) {
  if (sfs.size() < 2)
    throw Error("velocity reconstruction needs at least 2 frames, got " +
                std::to_string(sfs.size()));
  for (std::size_t t = 0; t < sfs.size(); ++t)
    if (sfs[t].empty() || !sfs[t].same_size(sfs[0]))
      throw Error("velocity reconstruction: SFS frame " + std::to_string(t + 1) +
                  " is empty or differs in size from frame 1");
  if (!needs_brightness) return;
  if (brightness.size() != sfs.size())
    throw Error("velocity reconstruction: " + std::to_string(brightness.size()) +
                " brightness frames for " + std::to_string(sfs.size()) + " SFS frames");
  for (std::size_t t = 0; t < brightness.size(); ++t)
    if (!brightness[t].same_size(sfs[0]))
      throw Error("velocity reconstruction: brightness frame " + std::to_string(t + 1) +
                  " differs in size from the SFS frames");
}

// A baseline's velocities (optical flow of the brightness frames), heights rebuilt by 3.40.
LayerFlow baseline(const std::vector<Field>& sfs, const std::vector<Field>& brightness,
                   ReconMethod method, const MassFlowParams& params,
                   const std::function<void(int)>& progress) {
  LayerFlow L;
  L.rebuilt.push_back(sfs[0]);
  MassFlowParams rebuild = params;
  rebuild.advection = false;
  HornSchunckParams hs;
  hs.scales = 1;  // the original single-scale method of Horn & Schunck (1981)
  hs.warps = 1;
  const NakajimaParams nk;
  for (std::size_t t = 0; t + 1 < sfs.size(); ++t) {
    const FlowField f = method == ReconMethod::HornSchunck
                            ? horn_schunck(brightness[t], brightness[t + 1], hs)
                            : nakajima_flow(brightness[t], brightness[t + 1], nk);
    L.rebuilt.push_back(rebuild_height_step(L.rebuilt.back(), f.u, f.v, rebuild));
    L.u.push_back(f.u);
    L.v.push_back(f.v);
    L.iterations.push_back(0);
    if (progress) progress(int(t) + 1);
  }
  return L;
}

Json iterations_json(const std::vector<int>& it) {
  Json a = Json::array();
  for (int n : it) a.push_back(n);
  return a;
}

}  // namespace

ReconMethod parse_recon_method(const std::string& name) {
  for (const MethodName& m : kMethods)
    if (name == m.name) return m.method;
  throw UsageError(
      "--method: unknown method '" + name +
      "' (expected basic, advection, multilayer, multilayer-sum, horn-schunck or nakajima)");
}

std::string recon_method_name(ReconMethod m) {
  for (const MethodName& n : kMethods)
    if (n.method == m) return n.name;
  throw Error("internal: unknown reconstruction method");
}

ClipVelocity reconstruct_velocities(const std::vector<Field>& sfs,
                                    const std::vector<Field>& brightness, ReconMethod method,
                                    const MassFlowParams& params,
                                    const std::function<void(int)>& progress) {
  const bool needs_brightness = method == ReconMethod::Basic ||
                                method == ReconMethod::HornSchunck ||
                                method == ReconMethod::Nakajima;
  check_inputs(sfs, brightness, needs_brightness);
  const Stopwatch t0;
  // The method decides the terms: basic has brightness and no advection, the extension the
  // reverse (Section 3.4).
  MassFlowParams p = params;
  p.brightness = method == ReconMethod::Basic;
  const bool multilayer = method == ReconMethod::Multilayer || method == ReconMethod::MultilayerSum;
  p.advection = method == ReconMethod::Advection || multilayer;

  ClipVelocity c;
  Json stats = Json::object();
  std::vector<Field> u, v;
  if (multilayer) {
    MultilayerParams ml;
    ml.velocity =
        method == ReconMethod::MultilayerSum ? LayerVelocity::Sum : LayerVelocity::Transport;
    MultilayerResult m = multilayer_flow(sfs, p, ml, progress);
    c.height = std::move(m.height);
    u = std::move(m.u);
    v = std::move(m.v);
    Json per_layer = Json::array();
    for (const auto& it : m.iterations) per_layer.push_back(iterations_json(it));
    stats["layers"] = m.layers;
    stats["residual_per_layer"] = m.residual;
    stats["sweeps_per_frame_per_layer"] = per_layer;
    std::vector<int> total(sfs.size() - 1, 0);
    for (const auto& it : m.iterations)
      for (std::size_t t = 0; t < it.size(); ++t) total[t] += it[t];
    stats["sweeps_per_frame"] = iterations_json(total);
  } else {
    LayerFlow L = method == ReconMethod::HornSchunck || method == ReconMethod::Nakajima
                      ? baseline(sfs, brightness, method, p, progress)
                      : solve_layer(sfs, brightness, p, progress);
    c.height = std::move(L.rebuilt);
    u = std::move(L.u);
    v = std::move(L.v);
    stats["layers"] = 1;
    stats["sweeps_per_frame"] = iterations_json(L.iterations);
  }
  // Frame T repeats the velocity of frame T-1.
  u.push_back(u.back());
  v.push_back(v.back());
  c.u = std::move(u);
  c.v = std::move(v);
  c.ed.resize(sfs.size());
  for (std::size_t t = 0; t < sfs.size(); ++t)
    c.ed[t] = t == 0 ? 0.0 : height_error(sfs[t], c.height[t]);
  stats["method"] = recon_method_name(method);
  stats["solver"] = params.solver == FlowSolverKind::Jacobi ? "jacobi" : "fast";
  stats["discretisation"] =
      params.discretisation == FlowDiscretisation::Energy ? "energy" : "thesis";
  stats["mean_ed"] = std::accumulate(c.ed.begin() + 1, c.ed.end(), 0.0) / double(c.ed.size() - 1);
  stats["seconds"] = t0.seconds();
  c.stats = std::move(stats);
  return c;
}

}  // namespace wc
