// The first stage of recon (thesis Figure 3.1, read as ../shared/docs/method.md): decode ->
// crop (ROI) or rectify -> luminance in [0,1] -> Gaussian low-pass -> Tsai-Shah SFS per frame
// (Appendix A), the frames overlapping in a pipeline. The rest is recon/recon_pipeline.cpp.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/field.h"
#include "core/frame_range.h"
#include "recon/preprocess.h"
#include "recon/recon_pipeline.h"
#include "recon/rectify.h"
#include "recon/video_reader.h"

namespace wc {

// Crop or rectification of each decoded frame, fixed for the clip.
struct FrameGeometry {
  std::optional<Roi> roi;
  std::optional<RectifyMap> map;
  int width = 0, height = 0;

  Field apply(const Field& frame) const;
};

// The geometry of opt's --roi / --rectify on this video, checked against its frame size; also
// refuses frames whose window of the velocity stage would not fit in memory (core/limits.h),
// saying how much it needs.
FrameGeometry make_geometry(const ReconOptions& opt, const VideoReader& video);

// One frame out of the decode stage: raw SFS depths, low-passed luminance, 8-bit input.
struct DecodedFrame {
  int index = 0;  // 0-based within the range
  Field depth, lowpassed;
  std::vector<std::uint8_t> input;  // processed input before the low-pass
};

// Whether the velocity method reads the low-passed luminance after SFS.
bool needs_brightness(ReconMethod m);

// The bytes of memory a recon of frames of this geometry holds at most (the window of frames
// of the velocity stage, the frames in flight, the solver and writer buffers): set by the
// frame size, not the clip length.
double recon_memory_bytes(const FrameGeometry& g);

// Decodes opt.frames of the video and runs the per-frame stages, frames overlapping in a
// pipeline: the first `skip` frames of the range are decoded and dropped (what a resumed run
// has already), then per frame done(f) in parallel once its SFS is done (any order) and
// collect(f) in frame order. Adds the stage times to tm.decode and tm.sfs. Returns the range
// read; throws Error when fewer than 2 frames decode.
FrameRange decode_frames(VideoReader& video, const FrameGeometry& geo, const ReconOptions& opt,
                         int skip, const std::function<void(DecodedFrame&)>& done,
                         const std::function<void(DecodedFrame&)>& collect, ReconTimings& tm);

}  // namespace wc
