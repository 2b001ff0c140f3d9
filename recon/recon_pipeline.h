// The whole reconstruction of thesis Chapter 3, read as ../shared/docs/method.md: decode ->
// crop or rectify -> luminance -> Gaussian low-pass -> Tsai-Shah SFS per frame (Appendix A) ->
// clip-wide robust rescale to [0,1] -> eq. 3.8 -> optional eq. 3.9 -> velocities by the chosen
// method (eqs. 3.10-3.45) with heights rebuilt from them (eq. 3.40) and the error of eq. 3.46
// -> foam (Section 4.5) -> a water patch folder (docs/formats.md), written atomically.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/frame_range.h"
#include "core/patch.h"
#include "recon/foam_extract.h"
#include "recon/mass_flow.h"
#include "recon/preprocess.h"
#include "recon/rectify.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/velocity_clip.h"

namespace wc {

struct ReconOptions {
  std::filesystem::path video;
  std::filesystem::path output;          // the patch folder
  std::optional<FrameRange> frames;      // all frames when empty
  std::optional<Roi> roi;                // crop (cannot be combined with rectify)
  std::optional<Rectification> rectify;  // oblique-camera rectification
  float sigma = 1.0f;                    // Gaussian low-pass before SFS (0 = none)
  SfsParams sfs;                         // iterations, light
  double range_lo_percent = 0.5;         // clip-wide robust rescale of the raw depths
  double range_hi_percent = 99.5;
  bool temporal_mean = true;  // eq. 3.9 (off for waterfalls)
  ReconMethod method = ReconMethod::Multilayer;
  MassFlowParams flow;              // alpha, beta, epsilon, base depth, solver...
  FoamParams foam;                  // threshold
  std::filesystem::path foam_mask;  // optional mask image (empty = none)
  bool compare = false;             // also run basic, advection, multilayer for ED
  bool write_inputs = true;         // input.####.png beside each frame
  ExrCompression frame_compression = ExrCompression::None;  // of frame.####.exr
  bool resume = false;  // keep a killed run's work (docs/reliability.md "Resume")
};

// Where the time went (seconds, wall clock).
struct ReconTimings {
  double decode = 0;  // decode, crop/rectify, luminance, low-pass, input PNGs
  double sfs = 0;     // Tsai-Shah per frame
  double normalise = 0;
  double velocity = 0;    // the chosen method, heights rebuilt from the velocities
  double compare = 0;     // the other methods of --compare
  double write = 0;       // foam and the frame EXRs
  double checkpoint = 0;  // saving the clip-wide stages for --resume (0 in a resumed run)
  double total = 0;
};

struct ReconReport {
  PatchInfo info;  // what patch.json says
  ReconTimings timings;
};

// The MassFlowParams a method runs with: basic keeps the brightness term and drops advection;
// advection and multilayer drop brightness and add advection (Section 3.4).
MassFlowParams flow_params_for(ReconMethod method, MassFlowParams base);

// Checks what can be checked before the video is opened (UsageError naming the flag).
void check_recon_options(const ReconOptions& opt);

// Runs everything and writes the patch; on any error nothing is left at opt.output. The
// patch is built as .PATCH.partial (core/resume_dir.h) with a checkpoint of the clip-wide
// stages; with opt.resume a killed run's checkpoint and complete frames are reused, and the
// patch is bit-identical to an uninterrupted run's (but for the timings in patch.json).
ReconReport run_recon(const ReconOptions& opt);

}  // namespace wc
