// The normalisation's first pass gathered outside it (recon/streaming_normalise.h: recon's
// decode pass adds each frame's depths to a per-thread histogram as it is decoded): the range,
// frame means and temporal mean are bit for bit those of normalise_heights.h on the whole
// clip, whatever order the frames were added in and however the histograms were split, at
// clip lengths that cut the mean pass's batches of 8 anywhere.
#include "recon/streaming_normalise.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/error.h"
#include "recon/normalise_heights.h"
#include "recon/preprocess.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/video_reader.h"

namespace wc {
namespace {

// Raw Tsai-Shah depths of the boiling pot's first n frames (crop 96x80 at 120,100).
std::vector<Field> pot_depths(int n) {
  VideoReader reader(WATERCAST_SHARED_DATA "/video/boiling_pot_352x288.avi");
  std::vector<Field> d;
  Field lum;
  while (int(d.size()) < n && reader.read(lum))
    d.push_back(sfs_tsai_shah(gaussian_lowpass(crop(lum, {120, 100, 96, 80}), 1.0f), SfsParams{}));
  return d;
}

bool same_bits(const Field& a, const Field& b) {
  return a.same_size(b) && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(StreamingNormalise, GatheredHistogramGivesTheWholeClipsNumbers) {
  const std::vector<Field> all = pot_depths(17);
  ASSERT_EQ(all.size(), 17u);
  for (int n : {17, 16, 9, 2}) {
    const std::vector<Field> raw(all.begin(), all.begin() + n);
    const FrameReader read = [&](int t, Field& f) { f = raw[std::size_t(t)]; };
    // Two histograms (two threads), frames added out of order: odd frames backwards, then even.
    HighHistogram a, b, merged;
    for (int t = n - 1; t >= 0; t -= 2) add_high_histogram(raw[std::size_t(t)], a);
    for (int t = n - 2; t >= 0; t -= 2) add_high_histogram(raw[std::size_t(t)], b);
    merge_high_histogram(merged, a);
    merge_high_histogram(merged, b);
    EXPECT_EQ(merged, high_histogram(n, read)) << n;
    for (bool temporal : {true, false}) {
      std::vector<Field> whole = raw;
      const HeightRange r = robust_range(whole, 0.5, 99.5);
      for (Field& h : whole) {
        rescale_to_unit(h, r);
        remove_frame_mean(h);
      }
      if (temporal) remove_temporal_mean(whole);
      const ClipNormalisation c = streaming_normalisation(n, read, 0.5, 99.5, temporal, &merged);
      EXPECT_EQ(c.range.lo, r.lo);
      EXPECT_EQ(c.range.hi, r.hi);
      Field f;
      for (int t = 0; t < n; ++t) {
        c.apply(raw[std::size_t(t)], t, f);
        EXPECT_TRUE(same_bits(f, whole[std::size_t(t)])) << n << " frames, frame " << t;
        f = raw[std::size_t(t)];
        c.apply(f, t, f);  // in place, as recon reads a spooled frame
        EXPECT_TRUE(same_bits(f, whole[std::size_t(t)])) << n << " frames, frame " << t;
      }
    }
  }
}

TEST(StreamingNormalise, RefusesAHistogramOfAnotherSize) {
  const std::vector<Field> raw(3, Field(4, 4, 1.0f));
  const FrameReader read = [&](int t, Field& f) { f = raw[std::size_t(t)]; };
  const HighHistogram bad(100, 0);
  EXPECT_THROW(streaming_normalisation(3, read, 0.5, 99.5, true, &bad), Error);
}

}  // namespace
}  // namespace wc
