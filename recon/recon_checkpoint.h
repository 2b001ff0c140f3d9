// The checkpoints of `watercast recon` (docs/reliability.md "Resume"), in the partial patch
// folder beside the spooled frames (recon/frame_spool.h):
//   .resume.clip - once the decode pass (decode, SFS: the spools of raw depths, input bytes and
//                  luminance) and the clip-wide normalisation are done: the frame range, the
//                  raw depth range, eq. 3.8's frame means and eq. 3.9's temporal mean, and the
//                  stage times so far;
//   .resume.flow - after each window of the velocity pass: its state (the rebuilt heights of
//                  the next frame per level, the ED and solver work per frame so far), the
//                  mean speed of each frame written, the --compare curves finished.
// Values are stored bit for bit (float32, float64), so a resumed run's patch is identical to an
// uninterrupted run's.
#pragma once
#include <filesystem>
#include <utility>
#include <vector>

#include "core/json_io.h"
#include "recon/streaming_normalise.h"
#include "recon/velocity_stream.h"

namespace wc {

struct ReconOptions;

struct ClipCheckpoint {
  int frames = 0;  // T
  ClipNormalisation norm;
  Json meta = Json::object();  // frames [A, B], stage_seconds
};

// Written atomically (AtomicFile). Throws Error on a write failure.
void write_clip_checkpoint(const std::filesystem::path& path, const ClipCheckpoint& c);
// False when the file is missing or not a complete checkpoint (the stages are then rerun).
bool read_clip_checkpoint(const std::filesystem::path& path, ClipCheckpoint& c);

struct FlowCheckpoint {
  VelocityState state;
  std::vector<double> speed;   // mean |(u, v)| of each frame written (0 where not yet)
  Json meta = Json::object();  // "compare": {method: ED per frame} of the curves finished
};

void write_flow_checkpoint(const std::filesystem::path& path, const FlowCheckpoint& c);
// sizes: the levels' sizes the state must have; T frames. False when missing or not matching.
bool read_flow_checkpoint(const std::filesystem::path& path,
                          const std::vector<std::pair<int, int>>& sizes, int frames,
                          FlowCheckpoint& c);

// Everything the patch depends on, for the resume manifest (exact values, not the tidied ones
// of patch.json): the video's identity, every option, the program.
Json recon_resume_key(const ReconOptions& o);

}  // namespace wc
