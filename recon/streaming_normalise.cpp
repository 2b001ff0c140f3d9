// Clip-wide normalisation from frames read one at a time (streaming_normalise.h).
// Order statistics: a float's bit pattern mapped to an unsigned key (sign bit set for the
// positives, all bits flipped for the negatives) orders like the value; a histogram of the
// keys' high halves locates each wanted rank's bin, a second pass histograms the low halves of
// the values in those bins, which gives the exact value at the rank (the key is the value).
#include "recon/streaming_normalise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

constexpr int kBins = 1 << 16;

std::uint32_t key_of(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

float value_of_key(std::uint32_t k) {
  const std::uint32_t u = (k & 0x80000000u) ? (k & 0x7fffffffu) : ~k;
  float v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

// Runs body(f, local) over every frame, frames spread over the threads, each thread with its
// own frame buffer and accumulator, merged under a lock.
template <typename Local, typename Body, typename Merge>
void over_frames(int frames, const FrameReader& read, const Local& init, const Body& body,
                 const Merge& merge) {
  std::mutex m;
  parallel_for(
      0, frames,
      [&](int f0, int f1) {
        Local local = init;
        Field f;
        for (int t = f0; t < f1; ++t) {
          read(t, f);
          body(f, local);
        }
        const std::lock_guard<std::mutex> lock(m);
        merge(local);
      },
      4);
}

using Histogram = HighHistogram;

void add_into(Histogram& a, const Histogram& b) {
  if (a.empty()) a.assign(b.size(), 0);
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
}

constexpr std::size_t kScanBlock = 16;

// Whether the high bin of one of the n values is one of `bins`. A non-finite value may answer
// yes (the caller skips it).
bool any_in_bins(const float* d, std::size_t n, const std::array<std::uint32_t, 4>& bins) {
  const std::uint32_t b0 = bins[0], b1 = bins[1], b2 = bins[2], b3 = bins[3];
  std::uint32_t hit = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t hb = key_of(d[i]) >> 16;
    hit |= std::uint32_t(hb == b0) | std::uint32_t(hb == b1) | std::uint32_t(hb == b2) |
           std::uint32_t(hb == b3);
  }
  return hit != 0;
}

// The value at each 0-based rank (ascending, < the count) of the sorted finite values, given
// the histogram of the high halves: one more pass over the frames.
std::vector<float> values_at_ranks(int frames, const FrameReader& read, const Histogram& high,
                                   const std::vector<std::int64_t>& ranks) {
  std::vector<std::uint32_t> bin_of(ranks.size());
  std::vector<std::int64_t> offset(ranks.size());
  std::int64_t below = 0;
  std::uint32_t bin = 0;
  for (std::size_t k = 0; k < ranks.size(); ++k) {
    while (below + high[bin] <= ranks[k]) below += high[bin++];
    bin_of[k] = bin;
    offset[k] = ranks[k] - below;
  }
  // The distinct bins, in order (bin_of ascends with the sorted ranks).
  std::vector<std::uint32_t> wanted;
  for (const std::uint32_t b : bin_of)
    if (wanted.empty() || wanted.back() != b) wanted.push_back(b);
  const std::uint32_t first = wanted.front(), span = wanted.back() - first;
  std::array<std::uint32_t, 4> bins4;  // the wanted bins, the last repeated to four
  for (std::size_t w = 0; w < bins4.size(); ++w) bins4[w] = wanted[std::min(w, wanted.size() - 1)];
  using Lows = std::vector<Histogram>;
  Lows low(wanted.size(), Histogram(kBins, 0));
  over_frames(
      frames, read, Lows(),
      [&](const Field& f, Lows& l) {
        if (l.empty()) l.assign(wanted.size(), Histogram(kBins, 0));
        // Most values lie in none of the (at most four) wanted bins: a block of them is first
        // scanned for one that does (a loop that vectorises), and only such blocks are counted.
        const float* d = f.data();
        for (std::size_t b0 = 0; b0 < f.size(); b0 += kScanBlock) {
          const std::size_t b1 = std::min(f.size(), b0 + kScanBlock);
          if (!any_in_bins(d + b0, b1 - b0, bins4)) continue;
          for (std::size_t i = b0; i < b1; ++i) {
            const float v = d[i];
            if (!std::isfinite(v)) continue;
            const std::uint32_t k = key_of(v), hb = k >> 16;
            if (hb - first > span) continue;  // outside every wanted bin
            for (std::size_t w = 0; w < wanted.size(); ++w)
              if (hb == wanted[w]) ++l[w][k & 0xffffu];
          }
        }
      },
      [&](const Lows& l) {
        for (std::size_t w = 0; w < l.size(); ++w) add_into(low[w], l[w]);
      });
  std::vector<float> out;
  for (std::size_t k = 0; k < ranks.size(); ++k) {
    const std::size_t w =
        std::size_t(std::find(wanted.begin(), wanted.end(), bin_of[k]) - wanted.begin());
    std::int64_t left = offset[k];
    std::uint32_t lo = 0;
    while (left >= low[w][lo]) left -= low[w][lo++];
    out.push_back(value_of_key(bin_of[k] << 16 | lo));
  }
  return out;
}

float interpolate(float at_floor, float at_next, double pos) {
  const double frac = pos - std::floor(pos);
  return float(at_floor + frac * (double(at_next) - at_floor));
}

// rescale_to_unit of normalise_heights.cpp, the same operations.
void rescale(const Field& raw, const HeightRange& r, Field& out) {
  if (!out.same_size(raw)) out = Field(raw.width(), raw.height());
  const double span = double(r.hi) - r.lo;
  if (!(span > 0)) {
    out.fill(0.5f);
    return;
  }
  const double inv = 1.0 / span, lo = r.lo;
  const float* in = raw.data();
  float* o = out.data();
  // std::clamp(x, 0.0, 1.0) written as the two selects it is (NaN and -0.0 pass through as
  // there), which the compiler vectorises.
  for (std::size_t i = 0; i < raw.size(); ++i) {
    double x = (double(in[i]) - lo) * inv;
    x = x < 0.0 ? 0.0 : x;
    x = 1.0 < x ? 1.0 : x;
    o[i] = float(x);
  }
}

}  // namespace

void add_high_histogram(const Field& f, HighHistogram& h) {
  if (h.empty()) h.assign(kBins, 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const float v = f.data()[i];
    if (std::isfinite(v)) ++h[key_of(v) >> 16];
  }
}

void merge_high_histogram(HighHistogram& into, const HighHistogram& h) {
  if (!h.empty()) add_into(into, h);
}

HighHistogram high_histogram(int frames, const FrameReader& read) {
  Histogram high;
  over_frames(
      frames, read, Histogram(), [](const Field& f, Histogram& l) { add_high_histogram(f, l); },
      [&](const Histogram& l) { merge_high_histogram(high, l); });
  if (high.empty()) high.assign(kBins, 0);
  return high;
}

HeightRange streaming_robust_range(int frames, const FrameReader& read, double lo_percent,
                                   double hi_percent, const HighHistogram* gathered) {
  if (!(lo_percent >= 0 && lo_percent <= hi_percent && hi_percent <= 100))
    throw Error("height range percentiles " + std::to_string(lo_percent) + ", " +
                std::to_string(hi_percent) + ": expected 0 <= lo <= hi <= 100");
  if (gathered && gathered->size() != std::size_t(kBins))
    throw Error("internal: a depth histogram of " + std::to_string(gathered->size()) + " bins");
  const Histogram high = gathered ? *gathered : high_histogram(frames, read);
  std::int64_t count = 0;
  for (std::int64_t c : high) count += c;
  if (count == 0) throw Error("height range: no finite height values in the clip");
  const double n1 = double(count - 1);
  const double plo = lo_percent / 100.0 * n1, phi = hi_percent / 100.0 * n1;
  const auto rank = [&](double pos, int next) {
    return std::min<std::int64_t>(std::int64_t(std::floor(pos)) + next, count - 1);
  };
  std::vector<std::int64_t> ranks = {rank(plo, 0), rank(plo, 1), rank(phi, 0), rank(phi, 1)};
  std::sort(ranks.begin(), ranks.end());
  const std::vector<float> vals = values_at_ranks(frames, read, high, ranks);
  const auto at = [&](std::int64_t r) {
    return vals[std::size_t(std::lower_bound(ranks.begin(), ranks.end(), r) - ranks.begin())];
  };
  HeightRange out;
  out.lo = interpolate(at(rank(plo, 0)), at(rank(plo, 1)), plo);
  out.hi = interpolate(at(rank(phi, 0)), at(rank(phi, 1)), phi);
  return out;
}

void ClipNormalisation::apply(const Field& raw, int t, Field& out) const {
  rescale(raw, range, out);  // out may be raw
  const float m = frame_mean[std::size_t(t)];
  float* o = out.data();
  if (temporal_mean.empty()) {
    for (std::size_t i = 0; i < out.size(); ++i) o[i] -= m;  // eq. 3.8
    return;
  }
  const double* tm = temporal_mean.data();
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float h = o[i] - m;  // eq. 3.8
    o[i] = float(h - tm[i]);   // eq. 3.9
  }
}

ClipNormalisation streaming_normalisation(int frames, const FrameReader& read, double lo_percent,
                                          double hi_percent, bool temporal_mean,
                                          const HighHistogram* gathered) {
  ClipNormalisation c;
  c.range = streaming_robust_range(frames, read, lo_percent, hi_percent, gathered);
  c.frame_mean.assign(std::size_t(frames), 0.0f);
  // kBatch frames at a time: each read, rescaled and its mean taken (a serial sum, as mean()
  // takes it) on one thread, the frames in parallel; then the batch's temporal sums per pixel
  // in frame order (as remove_temporal_mean adds them), pixels in parallel.
  constexpr int kBatch = 8;
  std::vector<Field> batch(std::size_t(std::min(kBatch, std::max(frames, 0))));
  std::vector<double> sum;
  for (int t0 = 0; t0 < frames; t0 += kBatch) {
    const int n = std::min(kBatch, frames - t0);
    parallel_for(
        0, n,
        [&](int k0, int k1) {
          for (int k = k0; k < k1; ++k) read(t0 + k, batch[std::size_t(k)]);
        },
        1);
    for (int k = 0; k < n; ++k) {
      const Field& raw = batch[std::size_t(k)];
      if (t0 + k == 0) {
        c.width = raw.width(), c.height = raw.height();
        if (temporal_mean) sum.assign(raw.size(), 0.0);
      } else if (raw.width() != c.width || raw.height() != c.height) {
        throw Error("temporal mean: frames differ in size (" + size_text(raw) + " vs " +
                    size_text(c.width, c.height) + ")");
      }
    }
    parallel_for(
        0, n,
        [&](int k0, int k1) {
          for (int k = k0; k < k1; ++k) {
            Field& r = batch[std::size_t(k)];
            rescale(r, c.range, r);
            c.frame_mean[std::size_t(t0 + k)] = float(mean(r));
          }
        },
        1);
    if (!temporal_mean) continue;
    const std::size_t px = sum.size();
    double* s = sum.data();
    parallel_for(0, int((px + 4095) / 4096), [&](int b0, int b1) {
      const std::size_t i0 = std::size_t(b0) * 4096, i1 = std::min(px, std::size_t(b1) * 4096);
      for (int k = 0; k < n; ++k) {
        const float* p = batch[std::size_t(k)].data();
        const float m = c.frame_mean[std::size_t(t0 + k)];
        for (std::size_t i = i0; i < i1; ++i) s[i] += double(p[i] - m);
      }
    });
  }
  if (temporal_mean) {
    const double inv_t = 1.0 / double(frames);
    for (double& s : sum) s *= inv_t;
    c.temporal_mean = std::move(sum);
  }
  return c;
}

}  // namespace wc
