// Anything that yields frame t of a water patch on demand (docs/architecture.md): a patch on
// disk, or an authoring operation over other sources. Nothing holds a whole clip; temporal
// statistics come from one streaming pass, cached.
#pragma once
#include <memory>
#include <mutex>

#include "core/patch.h"

namespace wc {

// Per-pixel temporal mean and standard deviation of every channel (height, sfs, u, v, foam).
struct PatchStats {
  PatchFrame mean, stddev;
};

class PatchSource {
 public:
  virtual ~PatchSource() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual int frames() const = 0;
  virtual double fps() const = 0;
  // Frame t, 1-based.
  virtual PatchFrame frame(int t) const = 0;

  // Streaming pass over all frames (Welford), computed on first use and cached.
  const PatchStats& stats() const;

 private:
  mutable std::once_flag stats_once_;
  mutable std::unique_ptr<PatchStats> stats_;
};

using PatchSourcePtr = std::shared_ptr<const PatchSource>;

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

 private:
  std::vector<PatchFrame> frames_;
  double fps_;
};

}  // namespace wc
