// Velocities and rebuilt heights for a whole clip, by one of the thesis's methods:
//   basic      - brightness + smoothness + mass conservation (eqs. 3.35-3.40)
//   advection  - no brightness term, advection in w_z (Section 3.4, eq. 3.41)
//   multilayer - advection method on a residual pyramid (Section 3.4, eq. 3.43), the patch's
//                velocity the water's transport velocity (recon/multilayer.h, LayerVelocity)
//   multilayer-sum - the same with the layers' velocities summed (eqs. 3.44-3.45 literally)
//   horn-schunck, nakajima - the baselines (velocities only; heights rebuilt with eq. 3.40)
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/json_io.h"
#include "recon/mass_flow.h"

namespace wc {

enum class ReconMethod { Basic, Advection, Multilayer, MultilayerSum, HornSchunck, Nakajima };

ReconMethod parse_recon_method(const std::string& name);  // UsageError on unknown names
std::string recon_method_name(ReconMethod m);

struct ClipVelocity {
  // One entry per frame, T in all. Velocity of frame t is the flow from t to t+1; the last
  // frame repeats the previous velocity (documented in docs/formats.md).
  std::vector<Field> height, u, v;
  std::vector<double> ed;       // eq. 3.46 per frame (frame 1 is 0: it is the SFS frame)
  Json stats = Json::object();  // iterations per frame, layers used, ...
};

// sfs: normalised SFS heights (after eqs. 3.8/3.9), T >= 2 frames. brightness: the
// low-passed luminance frames (used by basic, horn-schunck, nakajima). progress(frame) is
// called after each frame's velocity is done (may be empty).
ClipVelocity reconstruct_velocities(const std::vector<Field>& sfs,
                                    const std::vector<Field>& brightness, ReconMethod method,
                                    const MassFlowParams& params,
                                    const std::function<void(int)>& progress = {});

}  // namespace wc
