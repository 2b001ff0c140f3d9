// Multi-layer optimisation (thesis Section 3.4, eqs. 3.43-3.45, read as
// ../shared/docs/method.md and docs/recon_mass.md): velocities are recovered from the SFS
// heights and from a pyramid of residual surfaces at halving resolutions; the layers' rebuilt
// heights and velocities are summed after upsampling.
#pragma once
#include <functional>
#include <utility>
#include <vector>

#include "core/field.h"
#include "recon/mass_flow.h"

namespace wc {

// One layer over a clip: the velocity of every frame pair, solved with solve_mass_flow
// (the fast solver cold-starts every pair, Jacobi warm-starts runs of 16), and the heights rebuilt
// from it by eq. 3.40: rebuilt[0] = target[0], rebuilt[t+1] = rebuild_height_step(rebuilt[t], u[t],
// v[t]).
struct LayerFlow {
  std::vector<Field> u, v;      // T - 1 frame pairs: the flow from t to t+1
  std::vector<Field> rebuilt;   // T frames
  std::vector<int> iterations;  // solver work per frame pair (FlowResult::iterations)
};

// target: T >= 2 height frames of one size; brightness: T frames when params.brightness,
// else ignored. progress(n) is called (serialised, from any thread) each time a pair is solved,
// n = pairs solved so far (the pairs are solved in parallel runs, see multilayer.cpp).
LayerFlow solve_layer(const std::vector<Field>& target, const std::vector<Field>& brightness,
                      const MassFlowParams& params, const std::function<void(int)>& progress = {});

// The ×½ pyramid step: each 2x2 cell's mean (a last odd row / column alone), size ceil(w/2)
// x ceil(h/2).
Field halve(const Field& f);
// Back to w x h (w, h: the size halve() came from): bilinear at the cells' centres (fine
// pixel x at coarse coordinate x/2 - 1/4), borders clamped.
Field upsample(const Field& coarse, int w, int h);

// The pieces of the pyramid's sums, shared with the streamed reconstruction
// (recon/velocity_stream.cpp). sizes: every level's size, finest first; b at `level`.
// halve(a - b) without forming the difference (the same float operations).
Field halve_difference(const Field& a, const Field& b);
// The same into `out` (its storage reused at the same size).
void halve_difference(const Field& a, const Field& b, Field& out);
// Eq. 3.46 of a + up(b) against sfs without forming it: the same sum as height_error.
double height_error_of_sum(const Field& sfs, const Field& a, const Field& b, int level,
                           const std::vector<std::pair<int, int>>& sizes);
// a = k * a + s * up(b), up() through the intermediate levels, a row at a time.
void add_scaled_full(Field& a, float k, const Field& b, float s, int level,
                     const std::vector<std::pair<int, int>>& sizes);
// a += up(b) and eq. 3.46 of the new a against sfs, in one pass (b brought up once): the same
// floats as height_error_of_sum(sfs, a, b) then add_scaled_full(a, 1, b, 1).
double add_full_and_error(const Field& sfs, Field& a, const Field& b, int level,
                          const std::vector<std::pair<int, int>>& sizes);

// How the layers' velocities become the patch's one velocity (docs/recon_mass.md, "Multi-layer"):
//   Transport - the water's transport velocity: every layer is the same water, so one velocity
//               U should minimise the sum of the layers' energies; with each layer's energy a
//               quadratic about its own minimiser 2^i up(u_i) and its Hessian taken by its
//               per-pixel diagonal (α² + γβ²; the data part is ~1 % of it or less), that is the
//               weighted mean U = Σ c_i 2^i up(u_i) / Σ c_i, c_i = 16^-i (a coarse pixel covers
//               4^i fine ones, and the energy of U = 2^i u is 4^-i that of u). The default.
//   Sum       - eqs. 3.44-3.45 literally, U = Σ 2^i up(u_i): every residual layer moves with
//               the same water, so the sum multiplies the speed (×2.4 on a translation). Kept
//               for comparison with the thesis's Figure 3.11 (`--method multilayer-sum`).
// Heights are the sum of the layers' rebuilt heights (eq. 3.43) either way.
enum class LayerVelocity { Transport, Sum };

struct MultilayerParams {
  int max_layers = 6;  // layers tried at most
  int min_side = 8;    // no layer smaller than this in either direction
  LayerVelocity velocity = LayerVelocity::Transport;
};

struct MultilayerResult {
  std::vector<Field> height;     // T frames: Σ of the layers' rebuilt heights (eq. 3.43)
  std::vector<Field> u, v;       // T - 1 pairs: the layers' velocities combined (LayerVelocity)
  int layers = 0;                // layers kept
  std::vector<double> residual;  // mean ED (eq. 3.46) to the SFS heights after each layer tried
  std::vector<std::vector<int>> iterations;  // per layer kept, per frame pair
};

// Layer 0 targets the SFS heights; layer i+1 targets halve(target_i - rebuilt_i). A layer is
// kept while it lowers the clip's mean ED of the summed heights to the SFS heights; the
// first that does not (or max_layers, or min_side) ends the pyramid. Velocities of a layer
// at 1/2^i resolution are multiplied by 2^i as they are brought to full resolution, then
// combined as ml.velocity says. Every
// layer uses `params` (the advection method: brightness off, advection on), with depth
// d = H0 + its own (residual) heights. progress(t) is called for the pairs of layer 0.
MultilayerResult multilayer_flow(const std::vector<Field>& sfs, const MassFlowParams& params,
                                 const MultilayerParams& ml = {},
                                 const std::function<void(int)>& progress = {});

}  // namespace wc
