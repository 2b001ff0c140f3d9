// Height normalisation after shape-from-shading (thesis Section 3.2, read as method.md):
//   - the raw Tsai–Shah depths of a whole clip are mapped to [0,1] by a robust range (the
//     lo/hi percentiles of every value of every frame), clamped (the thesis's h ∈ [0,1]);
//   - eq. 3.8: h'(x,y,t) = h(x,y,t) − 1/(MN) Σ_i Σ_j h(i,j,t)  (per-frame mean removed);
//   - eq. 3.9: h'(x,y,t) = h(x,y,t) − 1/T Σ_i h(x,y,i)         (per-pixel temporal mean).
// The percentiles are exact (linear interpolation between the order statistics at ranks
// ⌊P/100·(N−1)⌋ and the next, as numpy's default): a 65,536-bin histogram over [min, max]
// finds the bin holding each rank, then nth_element sorts out that bin's few values. Two
// passes over the data, O(N); non-finite values are ignored.
#include "recon/normalise_heights.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

constexpr int kBins = 1 << 16;

struct ValueBounds {
  float lo = INFINITY, hi = -INFINITY;
  std::int64_t count = 0;  // finite values
};

// Calls body(frame) for every frame, in parallel over frames, then merge(local) once per
// chunk of frames under a lock; Local is the chunk's private accumulator.
template <typename Local, typename Body, typename Merge>
void over_frames(const std::vector<Field>& frames, const Local& init, const Body& body,
                 const Merge& merge) {
  std::mutex m;
  parallel_for(
      0, int(frames.size()),
      [&](int f0, int f1) {
        Local local = init;
        for (int f = f0; f < f1; ++f) body(frames[std::size_t(f)], local);
        std::lock_guard<std::mutex> lock(m);
        merge(local);
      },
      4);
}

ValueBounds finite_bounds(const std::vector<Field>& frames) {
  ValueBounds b;
  over_frames(
      frames, ValueBounds{},
      [](const Field& f, ValueBounds& l) {
        float lo = l.lo, hi = l.hi;
        std::int64_t n = 0;
        for (std::size_t i = 0; i < f.size(); ++i) {
          const float v = f.data()[i];
          if (!std::isfinite(v)) continue;
          lo = std::min(lo, v), hi = std::max(hi, v), ++n;
        }
        l.lo = lo, l.hi = hi, l.count += n;
      },
      [&](const ValueBounds& l) {
        b.lo = std::min(b.lo, l.lo), b.hi = std::max(b.hi, l.hi), b.count += l.count;
      });
  return b;
}

// Maps a finite value in [lo, hi] to its histogram bin (monotone in the value).
struct Binning {
  float lo;
  double scale;
  int bin(float v) const {
    const int b = int((double(v) - lo) * scale);
    return std::clamp(b, 0, kBins - 1);
  }
};

// The values at the given 0-based ranks of the sorted finite values (ranks ascending).
std::vector<float> values_at_ranks(const std::vector<Field>& frames, const ValueBounds& b,
                                   const std::vector<std::int64_t>& ranks) {
  if (b.hi == b.lo) return std::vector<float>(ranks.size(), b.lo);
  const Binning bins{b.lo, double(kBins) / (double(b.hi) - b.lo)};
  std::vector<std::int64_t> hist(kBins, 0);
  over_frames(
      frames, std::vector<std::int64_t>(),
      [&](const Field& f, std::vector<std::int64_t>& l) {
        if (l.empty()) l.assign(kBins, 0);
        for (std::size_t i = 0; i < f.size(); ++i) {
          const float v = f.data()[i];
          if (std::isfinite(v)) ++l[std::size_t(bins.bin(v))];
        }
      },
      [&](const std::vector<std::int64_t>& l) {
        for (std::size_t i = 0; i < l.size(); ++i) hist[i] += l[i];
      });
  // The bin holding each rank, and the rank's position inside that bin.
  std::vector<int> bin_of(ranks.size());
  std::vector<std::int64_t> offset(ranks.size());
  std::int64_t below = 0;
  int bin = 0;
  for (std::size_t k = 0; k < ranks.size(); ++k) {
    while (below + hist[std::size_t(bin)] <= ranks[k]) below += hist[std::size_t(bin++)];
    bin_of[k] = bin;
    offset[k] = ranks[k] - below;
  }
  // One more pass collects the values of those (at most ranks.size()) bins.
  std::vector<int> wanted(bin_of);
  // (resize rather than erase: GCC 12 at -O1 warns of a 0-byte memmove in erase's inlined move)
  wanted.resize(std::size_t(std::unique(wanted.begin(), wanted.end()) - wanted.begin()));
  using Buckets = std::vector<std::vector<float>>;
  Buckets inside(wanted.size());
  over_frames(
      frames, Buckets(wanted.size()),
      [&](const Field& f, Buckets& l) {
        for (std::size_t i = 0; i < f.size(); ++i) {
          const float v = f.data()[i];
          if (!std::isfinite(v)) continue;
          const int bv = bins.bin(v);
          for (std::size_t k = 0; k < wanted.size(); ++k)
            if (bv == wanted[k]) l[k].push_back(v);
        }
      },
      [&](const Buckets& l) {
        for (std::size_t k = 0; k < l.size(); ++k)
          inside[k].insert(inside[k].end(), l[k].begin(), l[k].end());
      });
  std::vector<float> out;
  for (std::size_t k = 0; k < ranks.size(); ++k) {
    std::vector<float>& vals =
        inside[std::size_t(std::find(wanted.begin(), wanted.end(), bin_of[k]) - wanted.begin())];
    auto nth = vals.begin() + offset[k];
    std::nth_element(vals.begin(), nth, vals.end());
    out.push_back(*nth);
  }
  return out;
}

// Linear interpolation between neighbouring order statistics at fractional rank `pos`.
float interpolate(float at_floor, float at_next, double pos) {
  const double frac = pos - std::floor(pos);
  return float(at_floor + frac * (double(at_next) - at_floor));
}

}  // namespace

HeightRange robust_range(const std::vector<Field>& frames, double lo_percent, double hi_percent) {
  if (!(lo_percent >= 0 && lo_percent <= hi_percent && hi_percent <= 100))
    throw Error("height range percentiles " + std::to_string(lo_percent) + ", " +
                std::to_string(hi_percent) + ": expected 0 <= lo <= hi <= 100");
  const ValueBounds b = finite_bounds(frames);
  if (b.count == 0) throw Error("height range: no finite height values in the clip");
  const double n1 = double(b.count - 1);
  const double plo = lo_percent / 100.0 * n1, phi = hi_percent / 100.0 * n1;
  const auto rank = [&](double pos, int next) {
    return std::min<std::int64_t>(std::int64_t(std::floor(pos)) + next, b.count - 1);
  };
  std::vector<std::int64_t> ranks = {rank(plo, 0), rank(plo, 1), rank(phi, 0), rank(phi, 1)};
  std::sort(ranks.begin(), ranks.end());  // values_at_ranks wants them ascending
  const std::vector<float> vals = values_at_ranks(frames, b, ranks);
  const auto value_of = [&](std::int64_t r) {
    return vals[std::size_t(std::lower_bound(ranks.begin(), ranks.end(), r) - ranks.begin())];
  };
  HeightRange out;
  out.lo = interpolate(value_of(rank(plo, 0)), value_of(rank(plo, 1)), plo);
  out.hi = interpolate(value_of(rank(phi, 0)), value_of(rank(phi, 1)), phi);
  return out;
}

void rescale_to_unit(Field& f, const HeightRange& r) {
  const double span = double(r.hi) - r.lo;
  // A constant clip has no shape: put it mid-range (the mean removals then make it 0).
  if (!(span > 0)) {
    f.fill(0.5f);
    return;
  }
  const double inv = 1.0 / span;
  parallel_for(0, f.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = f.row(y);
      for (int x = 0; x < f.width(); ++x)
        row[x] = float(std::clamp((double(row[x]) - r.lo) * inv, 0.0, 1.0));
    }
  });
}

void remove_frame_mean(Field& f) {
  if (f.empty()) return;
  const float m = float(mean(f));
  for (std::size_t i = 0; i < f.size(); ++i) f.data()[i] -= m;
}

void remove_temporal_mean(std::vector<Field>& frames) {
  if (frames.empty()) return;
  const int w = frames[0].width(), h = frames[0].height();
  for (const Field& f : frames)
    if (f.width() != w || f.height() != h)
      throw Error("temporal mean: frames differ in size (" + size_text(f) + " vs " +
                  size_text(w, h) + ")");
  const double inv_t = 1.0 / double(frames.size());
  parallel_for(0, h, [&](int y0, int y1) {
    std::vector<double> sum(std::size_t(w), 0.0);
    for (int y = y0; y < y1; ++y) {
      std::fill(sum.begin(), sum.end(), 0.0);
      for (const Field& f : frames) {
        const float* row = f.row(y);
        for (int x = 0; x < w; ++x) sum[x] += row[x];
      }
      for (Field& f : frames) {
        float* row = f.row(y);
        for (int x = 0; x < w; ++x) row[x] = float(row[x] - sum[x] * inv_t);
      }
    }
  });
}

}  // namespace wc
