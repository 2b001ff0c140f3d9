// Direct evaluation of an extension's tiling (see extend_tiles.h).
#include "author/extend_tiles.h"

#include <algorithm>
#include <mutex>
#include <utility>

#include "author/blend.h"
#include "author/cyclic_shift.h"
#include "author/shot_cache.h"
#include "core/error.h"
#include "core/parallel.h"

namespace wc {
namespace {

// Loops up to this size are held in memory (every frame read once); larger ones are read
// through their source each time.
constexpr std::size_t kHoldBytes = std::size_t(256) << 20;

class TiledExtension;

// Rows y0..y0+n-1 of one row of copies, x-blended, cropped to the output width: the inputs of
// a y blend's statistics.
class RowBand final : public ComputedPatchSource {
 public:
  RowBand(const TiledExtension& e, int row, int y0, int n) : e_(e), row_(row), y0_(y0), n_(n) {}
  int width() const override;
  int height() const override { return n_; }
  int frames() const override;
  double fps() const override;
  void frame_into(int t, PatchFrame& out) const override;

 private:
  const TiledExtension& e_;
  int row_, y0_, n_;
};

class TiledExtension final : public ComputedPatchSource {
 public:
  TiledExtension(PatchSourcePtr looped, int width, int height, int overlap, int nx, int ny,
                 std::vector<int> starts, std::string cache_key)
      : looped_(std::move(looped)),
        width_(width),
        height_(height),
        n_(overlap),
        nx_(nx),
        ny_(ny),
        w_(looped_->width()),
        h_(looped_->height()),
        starts_(std::move(starts)),
        cache_key_(std::move(cache_key)) {}

  int width() const override { return width_; }
  int height() const override { return height_; }
  int frames() const override { return looped_->frames(); }
  double fps() const override { return looped_->fps(); }

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    prepare();
    std::vector<PatchFrame> scratch;
    const std::vector<const PatchFrame*> tiles = tile_frames(t, 0, ny_, scratch);
    resize_frame(out, width_, height_);
    const int sy = h_ - n_;
    parallel_for(0, height_, [&](int y0, int y1) {
      std::vector<float> above(std::size_t(width_), 0.0f);
      for (int c = 0; c < kPatchChannels; ++c)
        for (int y = y0; y < y1; ++y) {
          const int r = ny_ == 1 ? 0 : std::min(y / sy, ny_ - 1);
          const int yl = y - r * sy;
          float* o = channel(out, c).row(y);
          fill_row(tiles, r, yl, c, o);
          if (r == 0 || yl >= n_) continue;
          // Eqs. 4.1–4.5 across the rows: row r-1's last rows over row r's first.
          fill_row(tiles, r - 1, h_ - n_ + yl, c, above.data());
          const BlendWeights& wt = yw_[std::size_t(r - 1)];
          const float* wa = wt.wa[c].row(yl);
          const float* wb = wt.wb[c].row(yl);
          const float* cc = wt.c[c].row(yl);
          for (int x = 0; x < width_; ++x)
            o[x] = wa[x] * above[std::size_t(x)] + wb[x] * o[x] + cc[x];
          if (c == kFoamChannel)
            for (int x = 0; x < width_; ++x) o[x] = std::clamp(o[x], 0.0f, 1.0f);
        }
    });
  }

  // Row yl of row r of copies, x-blended, columns 0..width-1 of channel c.
  void fill_row(const std::vector<const PatchFrame*>& tiles, int r, int yl, int c, float* o) const {
    const int sx = w_ - n_;
    for (int i = 0; i < nx_; ++i) {
      const int xs = i * sx;
      if (xs >= width_) break;
      const float* cur = channel(*tiles[std::size_t(r) * nx_ + i], c).row(yl);
      int x = xs;
      if (i > 0) {
        const float* prev = channel(*tiles[std::size_t(r) * nx_ + i - 1], c).row(yl) + sx;
        const BlendWeights& wt = xw_[std::size_t(r) * nx_ + i];
        const float* wa = wt.wa[c].row(yl);
        const float* wb = wt.wb[c].row(yl);
        const float* cc = wt.c[c].row(yl);
        const int end = std::min(xs + n_, width_);
        for (int k = 0; x < end; ++x, ++k) {
          float v = wa[k] * prev[k] + wb[k] * cur[k] + cc[k];
          if (c == kFoamChannel) v = std::clamp(v, 0.0f, 1.0f);
          o[x] = v;
        }
      }
      const int end = std::min(i + 1 < nx_ ? xs + w_ - n_ : xs + w_, width_);
      if (x < end) std::copy(cur + (x - xs), cur + (end - xs), o + x);
    }
  }

  // The frame of every copy in rows r0..r1-1 at output frame t (null elsewhere).
  std::vector<const PatchFrame*> tile_frames(int t, int r0, int r1,
                                             std::vector<PatchFrame>& scratch) const {
    std::vector<const PatchFrame*> f(std::size_t(nx_) * ny_, nullptr);
    scratch.resize(held_ ? 0 : f.size());
    const int period = looped_->frames();
    for (int r = r0; r < r1; ++r)
      for (int i = 0; i < nx_; ++i) {
        const std::size_t k = std::size_t(r) * nx_ + i;
        const int src = (starts_[k] - 1 + t - 1) % period + 1;
        f[k] = held_ ? &held_->frame_view(src, dummy_) : &looped_->frame_view(src, scratch[k]);
      }
    return f;
  }

  // The blend weights, from streaming passes over the overlaps only (once).
  void prepare() const {
    std::call_once(once_, [this] {
      const std::size_t frame_bytes = std::size_t(w_) * h_ * kPatchChannels * sizeof(float);
      if (std::size_t(looped_->frames()) * frame_bytes <= kHoldBytes) {
        std::vector<PatchFrame> all(std::size_t(looped_->frames()));
        for (int t = 1; t <= looped_->frames(); ++t)
          looped_->frame_into(t, all[std::size_t(t - 1)]);
        held_ = std::make_shared<MemoryPatchSource>(std::move(all), looped_->fps());
      }
      const PatchSourcePtr src = held_ ? PatchSourcePtr(held_) : looped_;
      const int T = looped_->frames();
      Field ax(n_, h_);
      for (int y = 0; y < h_; ++y)
        for (int i = 0; i < n_; ++i) ax(i, y) = float(double(i) / n_);  // eq. 4.2
      xw_.resize(std::size_t(nx_) * ny_);
      for (int r = 0; r < ny_; ++r)
        for (int i = 1; i < nx_ && i * (w_ - n_) < width_; ++i) {
          const PatchSourcePtr a = make_cyclic_shift(src, starts_[std::size_t(r) * nx_ + i - 1]);
          const PatchSourcePtr b = make_cyclic_shift(src, starts_[std::size_t(r) * nx_ + i]);
          xw_[std::size_t(r) * nx_ + i] = cached_blend_weights(  // author/shot_cache.h
              seam_key("-x-" + std::to_string(r) + "-" + std::to_string(i)), n_, h_, [&] {
                return corrected_blend_weights(*a, Region{w_ - n_, 0, n_, h_}, *b,
                                               Region{0, 0, n_, h_}, ax, T, true);
              });
        }
      Field ay(width_, n_);
      for (int y = 0; y < n_; ++y)
        for (int i = 0; i < width_; ++i) ay(i, y) = float(double(y) / n_);
      yw_.resize(std::size_t(std::max(0, ny_ - 1)));
      for (int r = 1; r < ny_ && r * (h_ - n_) < height_; ++r) {
        const RowBand a(*this, r - 1, h_ - n_, n_), b(*this, r, 0, n_);
        yw_[std::size_t(r - 1)] =
            cached_blend_weights(seam_key("-y-" + std::to_string(r)), width_, n_, [&] {
              return corrected_blend_weights(a, Region{0, 0, width_, n_}, b,
                                             Region{0, 0, width_, n_}, ay, T, true);
            });
      }
    });
  }

 private:
  PatchSourcePtr looped_;
  int width_, height_, n_, nx_, ny_, w_, h_;
  std::vector<int> starts_;
  std::string cache_key_;
  std::string seam_key(const std::string& seam) const {
    return cache_key_.empty() ? cache_key_ : cache_key_ + seam;
  }
  mutable std::once_flag once_;
  mutable std::shared_ptr<MemoryPatchSource> held_;
  mutable PatchFrame dummy_;
  mutable std::vector<BlendWeights> xw_;  // [r * nx + i]: copy i-1 into copy i of row r
  mutable std::vector<BlendWeights> yw_;  // [r - 1]: row r-1 into row r
  friend class RowBand;
};

int RowBand::width() const {
  return e_.width();
}
int RowBand::frames() const {
  return e_.frames();
}
double RowBand::fps() const {
  return e_.fps();
}
void RowBand::frame_into(int t, PatchFrame& out) const {
  check_frame(t);
  std::vector<PatchFrame> scratch;
  const std::vector<const PatchFrame*> tiles = e_.tile_frames(t, row_, row_ + 1, scratch);
  resize_frame(out, e_.width(), n_);
  for (int c = 0; c < kPatchChannels; ++c)
    for (int k = 0; k < n_; ++k) e_.fill_row(tiles, row_, y0_ + k, c, channel(out, c).row(k));
}

}  // namespace

PatchSourcePtr make_tiled_extension(PatchSourcePtr looped, int width, int height, int overlap,
                                    int nx, int ny, std::vector<int> starts,
                                    std::string cache_key) {
  const int w = looped->width(), h = looped->height();
  if ((nx > 1 && w < 2 * overlap) || (ny > 1 && h < 2 * overlap) ||
      width > (nx > 1 ? nx * (w - overlap) + overlap : w) ||
      height > (ny > 1 ? ny * (h - overlap) + overlap : h) || starts.size() != std::size_t(nx) * ny)
    throw Error("internal: tiled extension of " + size_text(nx, ny) + " copies does not fit");
  return std::make_shared<TiledExtension>(std::move(looped), width, height, overlap, nx, ny,
                                          std::move(starts), std::move(cache_key));
}

}  // namespace wc
