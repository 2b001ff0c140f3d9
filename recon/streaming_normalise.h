// The clip-wide height normalisation of thesis Section 3.2 (read as method.md) from frames
// read one at a time, for recon in bounded memory: the robust range of the raw Tsai-Shah
// depths (exact percentiles), eq. 3.8's frame means and eq. 3.9's per-pixel temporal mean are
// gathered in passes over the frames (each frame read again from the spool, never all held),
// then apply() normalises any one frame. The numbers are those of normalise_heights.h on the
// whole clip, bit for bit: the same order statistics, the same float and double operations in
// the same order (recon/streaming_normalise_test.cpp).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "core/field.h"
#include "recon/normalise_heights.h"

namespace wc {

// Reads frame t (0-based) of the clip into f (sized by the reader).
using FrameReader = std::function<void(int t, Field& f)>;

// The first of the range's two passes: a 65,536-bin histogram of the high 16 bits of the
// finite values' bit patterns. recon gathers it as the frames are decoded (one per thread,
// merged), so that the spooled depths are read back twice, not three times.
using HighHistogram = std::vector<std::int64_t>;
void add_high_histogram(const Field& f, HighHistogram& h);  // h sized on first use
void merge_high_histogram(HighHistogram& into, const HighHistogram& h);
HighHistogram high_histogram(int frames, const FrameReader& read);  // frames [0, frames)

// The same value as robust_range(all frames, lo, hi): exact order statistics found in two
// passes with 65,536-bin histograms of the floats' bit patterns (the high 16 bits, then the
// low 16 bits inside the bins that hold the wanted ranks). Non-finite values are ignored.
// `high`: the first pass's histogram of these frames when gathered already.
HeightRange streaming_robust_range(int frames, const FrameReader& read, double lo_percent,
                                   double hi_percent, const HighHistogram* high = nullptr);

struct ClipNormalisation {
  HeightRange range;
  std::vector<float> frame_mean;      // eq. 3.8, per frame, of the rescaled depths
  std::vector<double> temporal_mean;  // eq. 3.9, per pixel (empty when off)
  int width = 0, height = 0;
  // The normalised heights of frame t from its raw depths.
  void apply(const Field& raw, int t, Field& out) const;
};

// Three passes over the frames (two with `high`): the range (two), then the frame means and
// the temporal sums.
ClipNormalisation streaming_normalisation(int frames, const FrameReader& read, double lo_percent,
                                          double hi_percent, bool temporal_mean,
                                          const HighHistogram* high = nullptr);

}  // namespace wc
