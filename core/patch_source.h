// Anything that yields frame t of a water patch on demand (docs/architecture.md): a patch on
// disk, or an authoring operation over other sources. Nothing holds a whole clip; temporal
// statistics come from one streaming pass, cached.
#pragma once
#include <memory>
#include <mutex>
#include <vector>

#include "core/patch.h"

namespace wc {

// Per-pixel temporal mean and standard deviation of every channel (height, sfs, u, v, foam).
struct PatchStats {
  PatchFrame mean, stddev;
};

// The five channels of a frame in a fixed order (height, sfs, u, v, foam), for loops over them.
inline constexpr int kPatchChannels = 5;
inline constexpr int kFoamChannel = 4;
inline Field& channel(PatchFrame& f, int c) {
  Field* const ch[kPatchChannels] = {&f.height, &f.sfs, &f.u, &f.v, &f.foam};
  return *ch[c];
}
inline const Field& channel(const PatchFrame& f, int c) {
  const Field* const ch[kPatchChannels] = {&f.height, &f.sfs, &f.u, &f.v, &f.foam};
  return *ch[c];
}

// Makes f a w x h frame, keeping its storage when it already has that size (the values are
// then whatever was there: callers overwrite every pixel).
void resize_frame(PatchFrame& f, int w, int h);

class PatchSource {
 public:
  virtual ~PatchSource() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual int frames() const = 0;
  virtual double fps() const = 0;
  // Frame t, 1-based.
  virtual PatchFrame frame(int t) const = 0;
  // Frame t written into `out`, reusing out's storage when it already has the size, so a loop
  // over frames allocates nothing. Default: out = frame(t).
  virtual void frame_into(int t, PatchFrame& out) const { out = frame(t); }
  // Frame t by reference: the frame itself where the source holds it (MemoryPatchSource, or an
  // operation that passes frames through unchanged), otherwise `scratch` filled by frame_into.
  // The reference lives as long as the source and scratch.
  virtual const PatchFrame& frame_view(int t, PatchFrame& scratch) const {
    frame_into(t, scratch);
    return scratch;
  }

  // Mean and standard deviation of every pixel over all frames: one streaming pass of shifted
  // sums (compute_patch_stats), computed on first use and cached.
  const PatchStats& stats() const;

 private:
  mutable std::once_flag stats_once_;
  mutable std::unique_ptr<PatchStats> stats_;
};

using PatchSourcePtr = std::shared_ptr<const PatchSource>;

// Per-pixel temporal mean and (population) standard deviation of frames first..last of src:
// frames are read in batches (frame_view, no copy for in-memory sources), sums of the values
// minus frame `first` are accumulated in double per pixel, rows in parallel.
PatchStats compute_patch_stats(const PatchSource& src, int first, int last);

// Consecutive frames of one or more sources, by reference, for a streaming pass: up to kMax
// frames each, fewer once the frames that had to be computed into scratch (not held by their
// sources, see frame_view) take `budget` bytes, so a pass over computed sources stays within
// memory while one over in-memory frames reads them in long batches without copies.
class FrameBatch {
 public:
  static constexpr int kMax = 16;
  FrameBatch(std::vector<const PatchSource*> sources, std::size_t budget = std::size_t(32) << 20);
  // Fetches frames t0, t0+1, ... (at most `last`) of every source; returns how many.
  int fill(int t0, int last);
  // Frame t0 + k of source s from the last fill.
  const PatchFrame& at(int s, int k) const { return *view_[std::size_t(s) * kMax + k]; }

 private:
  std::vector<const PatchSource*> sources_;
  std::size_t budget_;
  std::vector<PatchFrame> scratch_;  // kMax per source, never reallocated
  std::vector<const PatchFrame*> view_;
};

// A source computed from other sources: subclasses implement frame_into; frame(t) allocates a
// frame and fills it.
class ComputedPatchSource : public PatchSource {
 public:
  PatchFrame frame(int t) const final;
  void frame_into(int t, PatchFrame& out) const override = 0;

 protected:
  // Throws wc::Error unless 1 <= t <= frames().
  void check_frame(int t) const;
};

// Scratch frames for an operation's inputs, reused across calls and safe to use from several
// threads at once: acquire() hands out a frame (kept sized from its last use) and the lease
// gives it back.
class FramePool {
 public:
  class Lease {
   public:
    Lease(const FramePool* pool, std::unique_ptr<PatchFrame> f)
        : pool_(pool), frame_(std::move(f)) {}
    Lease(Lease&&) = default;
    Lease& operator=(Lease&&) = delete;
    ~Lease();
    PatchFrame& operator*() const { return *frame_; }
    PatchFrame* operator->() const { return frame_.get(); }

   private:
    const FramePool* pool_;
    std::unique_ptr<PatchFrame> frame_;
  };
  Lease acquire() const;

 private:
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<PatchFrame>> free_;
};

// A patch folder on disk.
class DiskPatchSource : public PatchSource {
 public:
  explicit DiskPatchSource(const std::filesystem::path& dir) : reader_(dir) {}
  int width() const override { return reader_.info().width; }
  int height() const override { return reader_.info().height; }
  int frames() const override { return reader_.info().frames; }
  double fps() const override { return reader_.info().fps; }
  PatchFrame frame(int t) const override { return reader_.frame(t); }
  const PatchInfo& info() const { return reader_.info(); }

 private:
  PatchReader reader_;
};

// Frames held in memory (tests, small synthetic patches).
class MemoryPatchSource : public PatchSource {
 public:
  MemoryPatchSource(std::vector<PatchFrame> frames, double fps);
  int width() const override { return frames_.empty() ? 0 : frames_[0].width(); }
  int height() const override { return frames_.empty() ? 0 : frames_[0].rows(); }
  int frames() const override { return int(frames_.size()); }
  double fps() const override { return fps_; }
  PatchFrame frame(int t) const override;
  void frame_into(int t, PatchFrame& out) const override;
  const PatchFrame& frame_view(int t, PatchFrame& scratch) const override;

 private:
  const PatchFrame& stored(int t) const;
  std::vector<PatchFrame> frames_;
  double fps_;
};

}  // namespace wc
