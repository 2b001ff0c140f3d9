#include "core/patch_source.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

void resize_frame(PatchFrame& f, int w, int h) {
  if (f.width() != w || f.rows() != h) f = PatchFrame(w, h);
}

FrameBatch::FrameBatch(std::vector<const PatchSource*> sources, std::size_t budget)
    : sources_(std::move(sources)),
      budget_(budget),
      scratch_(sources_.size() * kMax),
      view_(sources_.size() * kMax, nullptr) {}

int FrameBatch::fill(int t0, int last) {
  std::size_t used = 0;
  int n = 0;
  while (n < kMax && t0 + n <= last && (n == 0 || used < budget_)) {
    for (std::size_t s = 0; s < sources_.size(); ++s) {
      PatchFrame& scratch = scratch_[s * kMax + n];
      const PatchFrame& f = sources_[s]->frame_view(t0 + n, scratch);
      view_[s * kMax + n] = &f;
      if (&f == &scratch)
        used += std::size_t(f.width()) * f.rows() * kPatchChannels * sizeof(float);
    }
    ++n;
  }
  return n;
}

PatchStats compute_patch_stats(const PatchSource& src, int first, int last) {
  const int w = src.width(), h = src.height();
  const int n = last - first + 1;
  if (first < 1 || last > src.frames() || n < 1)
    throw Error("patch statistics: frames " + std::to_string(first) + "-" + std::to_string(last) +
                " are outside 1-" + std::to_string(src.frames()));
  const std::size_t px = std::size_t(w) * h;
  PatchFrame scratch0;
  const PatchFrame shift = src.frame_view(first, scratch0);  // copy: the shift of the sums
  std::vector<double> s1(kPatchChannels * px, 0.0), s2(kPatchChannels * px, 0.0);
  FrameBatch batch({&src});
  for (int t0 = first, nb = 0; t0 <= last; t0 += nb) {
    nb = batch.fill(t0, last);
    parallel_for(  // frame by frame down each plane, in chunks of 32 rows
        0, h,
        [&](int y0, int y1) {
          for (int k = 0; k < nb; ++k)
            for (int c = 0; c < kPatchChannels; ++c)
              for (int y = y0; y < y1; ++y) {
                const float* k0 = channel(shift, c).row(y);
                const float* in = channel(batch.at(0, k), c).row(y);
                double* a1 = s1.data() + c * px + std::size_t(y) * w;
                double* a2 = s2.data() + c * px + std::size_t(y) * w;
                for (int x = 0; x < w; ++x) {
                  const double d = double(in[x]) - double(k0[x]);
                  a1[x] += d;
                  a2[x] += d * d;
                }
              }
        },
        32);
  }
  PatchStats s;
  s.mean = PatchFrame(w, h);
  s.stddev = PatchFrame(w, h);
  parallel_for(0, h, [&](int y0, int y1) {
    for (int c = 0; c < kPatchChannels; ++c)
      for (int y = y0; y < y1; ++y) {
        const float* k0 = channel(shift, c).row(y);
        const double* a1 = s1.data() + c * px + std::size_t(y) * w;
        const double* a2 = s2.data() + c * px + std::size_t(y) * w;
        float* mu = channel(s.mean, c).row(y);
        float* sd = channel(s.stddev, c).row(y);
        for (int x = 0; x < w; ++x) {
          const double m = a1[x] / n;
          mu[x] = float(double(k0[x]) + m);
          sd[x] = float(std::sqrt(std::max(0.0, a2[x] / n - m * m)));
        }
      }
  });
  return s;
}

const PatchStats& PatchSource::stats() const {
  std::call_once(stats_once_, [this] {
    const int n = frames();
    if (n < 1) {
      stats_ = std::make_unique<PatchStats>();
      stats_->mean = PatchFrame(width(), height());
      stats_->stddev = PatchFrame(width(), height());
      return;
    }
    stats_ = std::make_unique<PatchStats>(compute_patch_stats(*this, 1, n));
  });
  return *stats_;
}

PatchFrame ComputedPatchSource::frame(int t) const {
  PatchFrame f;
  frame_into(t, f);
  return f;
}

void ComputedPatchSource::check_frame(int t) const {
  if (t < 1 || t > frames())
    throw Error("frame " + std::to_string(t) + " out of range 1-" + std::to_string(frames()));
}

FramePool::Lease::~Lease() {
  if (!frame_ || !pool_) return;
  std::lock_guard<std::mutex> lock(pool_->mutex_);
  if (pool_->free_.size() < 8) pool_->free_.push_back(std::move(frame_));
}

FramePool::Lease FramePool::acquire() const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      auto f = std::move(free_.back());
      free_.pop_back();
      return Lease(this, std::move(f));
    }
  }
  return Lease(this, std::make_unique<PatchFrame>());
}

MemoryPatchSource::MemoryPatchSource(std::vector<PatchFrame> frames, double fps)
    : frames_(std::move(frames)), fps_(fps) {
  for (const auto& f : frames_)
    if (f.width() != frames_[0].width() || f.rows() != frames_[0].rows())
      throw Error("memory patch: frames differ in size");
}

const PatchFrame& MemoryPatchSource::stored(int t) const {
  if (t < 1 || t > frames()) throw Error("frame " + std::to_string(t) + " out of range");
  return frames_[std::size_t(t - 1)];
}

PatchFrame MemoryPatchSource::frame(int t) const {
  return stored(t);
}

void MemoryPatchSource::frame_into(int t, PatchFrame& out) const {
  out = stored(t);
}

const PatchFrame& MemoryPatchSource::frame_view(int t, PatchFrame&) const {
  return stored(t);
}

}  // namespace wc
