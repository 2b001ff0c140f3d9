// Velocities and rebuilt heights of a clip computed over a sliding window of frames (recon in
// bounded memory, docs/recon_pipeline.md "Memory"): the same numbers as
// reconstruct_velocities (recon/velocity_clip.h), bit for bit, without the clip in memory.
// What the methods read across time: a frame pair's flow reads frames t and t+1 only (the fast
// solver cold-starts every pair; Jacobi warm-starts along runs of 16 pairs, which a window of
// a multiple of 16 pairs never cuts); eq. 3.40 rebuilds frame t+1 from frame t; the
// multi-layer pyramid's next target is halve(target - rebuilt) of the same frame. So a window
// of W pairs needs only the last frame of the window before it (its targets and rebuilt
// heights per layer: VelocityState). The one clip-wide decision, the multi-layer pyramid's
// depth (a layer is kept while it lowers the clip's mean ED, recon/multilayer.h), is taken
// after the pass: every layer the sizes allow is solved, each frame's ED of every partial sum
// recorded, and the layers handed to the sink (recon spools them, then sums the kept ones).
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/field.h"
#include "core/json_io.h"
#include "recon/mass_flow.h"
#include "recon/multilayer.h"
#include "recon/streaming_normalise.h"
#include "recon/velocity_clip.h"

namespace wc {

struct VelocityInput {
  int frames = 0;          // T >= 2
  FrameReader sfs;         // normalised SFS heights of frame t (0-based)
  FrameReader brightness;  // low-passed luminance, for the methods that read it
};

// The levels a method solves: one for the single-layer methods, every level of the pyramid
// the sizes allow for multilayer (finest first).
std::vector<std::pair<int, int>> velocity_levels(ReconMethod method, int width, int height,
                                                 const MultilayerParams& ml = {});

// What the pass carries from one window to the next, and what a resumed run restores.
struct VelocityState {
  int next = 0;                              // frames [0, next) handed to the sink
  std::vector<Field> rebuilt;                // per level: rebuilt heights of frame `next`
  std::vector<std::vector<double>> ed;       // per level, per frame: ED of the sum of
                                             // levels 0..i (eq. 3.46; frame 0: 0)
  std::vector<std::vector<int>> iterations;  // per level, per pair
  // A level >= 1 whose solver failed (a degenerate system) is not solved further, and when
  // the layer choice reaches it the pyramid ends there (choose_layers; the whole-clip
  // multilayer_flow stops at such a layer too); velocity_stats records it as failed_layer.
  int failed_level = -1;
  std::string failed_what;
  bool done() const { return !ed.empty() && next >= int(ed[0].size()); }
};

// One frame's results: per level, the rebuilt heights and the velocity (level i at its own
// size, velocities in that level's pixels; the last frame repeats the last pair's velocity).
struct VelocityFrame {
  int t = 0;
  std::vector<const Field*> rebuilt, u, v;
  const Field* sfs = nullptr;  // the normalised SFS heights of frame t (level 0's target)
};

struct VelocitySink {
  // The frames of one window, in order (every frame once, in frame order over the calls).
  std::function<void(const std::vector<VelocityFrame>&)> frames;
  // After each window, with the state a resumed run would start from.
  std::function<void(const VelocityState&)> checkpoint;
};

// Frames [state.next, T) (state.next = 0 and empty vectors for a fresh run); `window` pairs
// at a time (rounded up to a multiple of 16). progress(n): n pairs of level 0 done so far.
void stream_velocities(const VelocityInput& in, ReconMethod method, const MassFlowParams& params,
                       VelocityState& state, const VelocitySink& sink, int window = 16,
                       const std::function<void(int)>& progress = {});

// The multi-layer pyramid's depth, as multilayer_flow decides it from the levels' mean EDs.
struct LayerChoice {
  int layers = 1;
  std::vector<double> residual;  // mean ED after each level tried (multilayer.h)
};
LayerChoice choose_layers(const VelocityState& done);

// The patch's heights and velocity of one frame from its levels (the first `layers`): the sum
// of the rebuilt heights (eq. 3.43) and the layers' velocities combined as `velocity` says,
// the same float operations as multilayer_flow. A single level is copied.
void combine_levels(const VelocityFrame& f, int layers, LayerVelocity velocity,
                    const std::vector<std::pair<int, int>>& sizes, Field& height, Field& u,
                    Field& v);

// The velocity statistics of patch.json (metrics.velocity) for a finished pass, as
// reconstruct_velocities reports them; ed: the per-frame ED of the result.
Json velocity_stats(ReconMethod method, const MassFlowParams& params, const VelocityState& done,
                    const LayerChoice& choice, std::vector<double>& ed, double seconds);

}  // namespace wc
