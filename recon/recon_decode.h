// The first stage of recon (thesis Figure 3.1, read as ../shared/docs/method.md): decode ->
// crop (ROI) or rectify -> luminance in [0,1] -> Gaussian low-pass -> Tsai-Shah SFS per frame
// (Appendix A), the frames overlapping in a pipeline. The rest is recon/recon_pipeline.cpp.
#pragma once
#include <cstdint>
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
// refuses a clip whose fields would not fit in memory (core/limits.h), saying how much it needs.
FrameGeometry make_geometry(const ReconOptions& opt, const VideoReader& video);

// The clip as the later stages need it: raw SFS depths, low-passed luminance, 8-bit input.
struct DecodedClip {
  FrameRange range;
  std::vector<Field> heights;                    // raw Tsai-Shah depths, then normalised in place
  std::vector<Field> brightness;                 // low-passed luminance
  std::vector<std::vector<std::uint8_t>> input;  // processed input before the low-pass
};

// Whether the velocity method reads the low-passed luminance after SFS.
bool needs_brightness(ReconMethod m);

// Decodes opt.frames of the video and runs the per-frame stages; adds their times to
// tm.decode and tm.sfs. Throws Error when fewer than 2 frames decode.
DecodedClip decode_clip(VideoReader& video, const FrameGeometry& geo, const ReconOptions& opt,
                        ReconTimings& tm);

}  // namespace wc
