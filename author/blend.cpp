// Damping-corrected blending of two overlapping patches: thesis eqs. 4.1 (linear blend),
// 4.2 (alpha = x/N), 4.3 (target standard deviation), 4.4-4.5 (rescale about the temporal
// mean). The statistics of the linear blend come from one pass over the overlap:
//   mu = (1-a) muA + a muB,
//   sigma_blend^2 = (1-a)^2 varA + a^2 varB + 2 a (1-a) cov(A, B),
// so frame t is out = wa A + wb B + c with precomputed per-pixel weights.
#include "author/blend.h"

#include <algorithm>
#include <cmath>

#include "author/crop.h"
#include "author/shot_cache.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/parallel.h"

namespace wc {
namespace {

// A blend that nearly cancels (strongly anti-correlated inputs) cannot be restored; the scale
// is limited so noise is not amplified without bound.
constexpr double kMaxScale = 8.0;

// Sums over frames of (value - value at the first frame) for a and b, per pixel and channel.
struct CrossSums {
  std::vector<double> sa, sb, saa, sbb, sab;
  explicit CrossSums(std::size_t n) : sa(n), sb(n), saa(n), sbb(n), sab(n) {}
};

// Adds one frame of a and b to the sums of region rows y0..y1. The reads are short pieces of
// long rows, which the hardware prefetcher follows poorly: rows are fetched 4 ahead.
void accumulate(const PatchFrame& A, Region ra, const PatchFrame& B, Region rb,
                const PatchFrame& A0, const PatchFrame& B0, CrossSums& s, int y0, int y1) {
  constexpr int kAhead = 4;
  const std::size_t px = std::size_t(ra.w) * ra.h;
  for (int c = 0; c < kPatchChannels; ++c)
    for (int y = y0; y < y1; ++y) {
      const float* a = channel(A, c).row(ra.y0 + y) + ra.x0;
      const float* b = channel(B, c).row(rb.y0 + y) + rb.x0;
      const float* a0 = channel(A0, c).row(ra.y0 + y) + ra.x0;
      const float* b0 = channel(B0, c).row(rb.y0 + y) + rb.x0;
      if (y + kAhead < y1) {
        const float* na = channel(A, c).row(ra.y0 + y + kAhead) + ra.x0;
        const float* nb = channel(B, c).row(rb.y0 + y + kAhead) + rb.x0;
        for (int x = 0; x < ra.w; x += 16) {
          __builtin_prefetch(na + x);
          __builtin_prefetch(nb + x);
        }
      }
      const std::size_t o = c * px + std::size_t(y) * ra.w;
      double *sa = &s.sa[o], *sb = &s.sb[o], *saa = &s.saa[o], *sbb = &s.sbb[o], *sab = &s.sab[o];
      for (int x = 0; x < ra.w; ++x) {
        const double da = double(a[x]) - a0[x], db = double(b[x]) - b0[x];
        sa[x] += da;
        sb[x] += db;
        saa[x] += da * da;
        sbb[x] += db * db;
        sab[x] += da * db;
      }
    }
}

class BlendSource final : public ComputedPatchSource {
 public:
  BlendSource(PatchSourcePtr a, PatchSourcePtr b, BlendAxis axis, int overlap, bool correct,
              std::string cache_key)
      : a_(std::move(a)),
        b_(std::move(b)),
        axis_(axis),
        n_(overlap),
        correct_(correct),
        cache_key_(correct ? std::move(cache_key) : std::string()) {}

  int width() const override {
    return axis_ == BlendAxis::X ? a_->width() + b_->width() - n_ : a_->width();
  }
  int height() const override {
    return axis_ == BlendAxis::Y ? a_->height() + b_->height() - n_ : a_->height();
  }
  int frames() const override { return a_->frames(); }
  double fps() const override { return a_->fps(); }

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    const BlendWeights& wt = weights();
    auto sa = pool_.acquire();
    auto sb = pool_.acquire();
    const PatchFrame& A = a_->frame_view(t, *sa);
    const PatchFrame& B = b_->frame_view(t, *sb);
    const int w = width(), h = height();
    resize_frame(out, w, h);
    if (axis_ == BlendAxis::X)
      parallel_for(0, h, [&](int y0, int y1) { rows_x(A, B, wt, out, y0, y1); });
    else
      parallel_for(0, h, [&](int y0, int y1) { rows_y(A, B, wt, out, y0, y1); });
  }

 private:
  // Columns 0..wA-N-1 from A, the overlap blended, the rest from B.
  void rows_x(const PatchFrame& A, const PatchFrame& B, const BlendWeights& wt, PatchFrame& out,
              int y0, int y1) const {
    const int wa = a_->width(), wb = b_->width(), lead = wa - n_;
    for (int c = 0; c < kPatchChannels; ++c)
      for (int y = y0; y < y1; ++y) {
        const float* ra = channel(A, c).row(y);
        const float* rb = channel(B, c).row(y);
        float* o = channel(out, c).row(y);
        std::copy(ra, ra + lead, o);
        blend_row(ra + lead, rb, wt, c, y, o + lead);
        std::copy(rb + n_, rb + wb, o + wa);
      }
  }

  // Rows 0..hA-N-1 from A, the overlap rows blended, the rest from B.
  void rows_y(const PatchFrame& A, const PatchFrame& B, const BlendWeights& wt, PatchFrame& out,
              int y0, int y1) const {
    const int w = width(), lead = a_->height() - n_;
    for (int c = 0; c < kPatchChannels; ++c)
      for (int y = y0; y < y1; ++y) {
        float* o = channel(out, c).row(y);
        if (y < lead) {
          const float* ra = channel(A, c).row(y);
          std::copy(ra, ra + w, o);
        } else if (y < lead + n_) {
          blend_row(channel(A, c).row(y), channel(B, c).row(y - lead), wt, c, y - lead, o);
        } else {
          const float* rb = channel(B, c).row(y - lead);
          std::copy(rb, rb + w, o);
        }
      }
  }

  // One row of the overlap region: out = wa a + wb b + c (foam clamped to [0, 1]).
  static void blend_row(const float* a, const float* b, const BlendWeights& wt, int c, int y,
                        float* o) {
    const float* wa = wt.wa[c].row(y);
    const float* wb = wt.wb[c].row(y);
    const float* cc = wt.c[c].row(y);
    const int n = wt.width;
    for (int x = 0; x < n; ++x) o[x] = wa[x] * a[x] + wb[x] * b[x] + cc[x];
    if (c == kFoamChannel)
      for (int x = 0; x < n; ++x) o[x] = std::clamp(o[x], 0.0f, 1.0f);
  }

  const BlendWeights& weights() const {
    std::call_once(once_, [this] {
      const bool x = axis_ == BlendAxis::X;
      const int w = x ? n_ : a_->width(), h = x ? a_->height() : n_;
      Field alpha(w, h);
      for (int y = 0; y < h; ++y)
        for (int i = 0; i < w; ++i) alpha(i, y) = float(double(x ? i : y) / n_);  // eq. 4.2
      const Region ra = x ? Region{a_->width() - n_, 0, w, h} : Region{0, a_->height() - n_, w, h};
      const Region rb{0, 0, w, h};
      weights_ = cached_blend_weights(cache_key_, w, h, [&] {  // author/shot_cache.h
        return corrected_blend_weights(*a_, ra, *b_, rb, alpha, frames(), correct_);
      });
    });
    return weights_;
  }

  PatchSourcePtr a_, b_;
  BlendAxis axis_;
  int n_;
  bool correct_;
  std::string cache_key_;
  FramePool pool_;
  mutable std::once_flag once_;
  mutable BlendWeights weights_;
};

}  // namespace

BlendWeights corrected_blend_weights(const PatchSource& a, Region ra, const PatchSource& b,
                                     Region rb, const Field& alpha, int frames,
                                     bool damping_correction) {
  const int w = ra.w, h = ra.h;
  if (rb.w != w || rb.h != h || alpha.width() != w || alpha.height() != h)
    throw Error("blend weights: regions differ in size");
  BlendWeights out;
  out.width = w;
  out.height = h;
  for (int c = 0; c < kPatchChannels; ++c) {
    out.wa[c] = Field(w, h);
    out.wb[c] = Field(w, h);
    out.c[c] = Field(w, h);
  }
  if (!damping_correction) {
    for (int c = 0; c < kPatchChannels; ++c)
      for (std::size_t i = 0; i < alpha.size(); ++i) {
        out.wa[c].data()[i] = 1.0f - alpha.data()[i];
        out.wb[c].data()[i] = alpha.data()[i];
      }
    return out;
  }
  // The streaming pass: frames in batches, sums shifted by the first frame's values.
  const std::size_t px = std::size_t(w) * h;
  CrossSums s(kPatchChannels * px);
  PatchFrame sa0, sb0;
  const PatchFrame A0 = a.frame_view(1, sa0), B0 = b.frame_view(1, sb0);
  FrameBatch batch({&a, &b});
  for (int t0 = 1, nb = 0; t0 <= frames; t0 += nb) {
    nb = batch.fill(t0, frames);
    parallel_for(  // chunks of 32 rows: longer runs down each plane
        0, h,
        [&](int y0, int y1) {
          for (int k = 0; k < nb; ++k)
            accumulate(batch.at(0, k), ra, batch.at(1, k), rb, A0, B0, s, y0, y1);
        },
        32);
  }
  // Eqs. 4.3-4.5 folded into per-pixel weights.
  const double n = frames;
  parallel_for(0, h, [&](int y0, int y1) {
    for (int c = 0; c < kPatchChannels; ++c)
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t i = c * px + std::size_t(y) * w + x;
          const double al = alpha(x, y);
          const double ma = s.sa[i] / n, mb = s.sb[i] / n;
          const double va2 = std::max(0.0, s.saa[i] / n - ma * ma);
          const double vb2 = std::max(0.0, s.sbb[i] / n - mb * mb);
          const double cov = s.sab[i] / n - ma * mb;
          const double mu = (1 - al) * (channel(A0, c).row(ra.y0 + y)[ra.x0 + x] + ma) +
                            al * (channel(B0, c).row(rb.y0 + y)[rb.x0 + x] + mb);
          const double var = (1 - al) * (1 - al) * va2 + al * al * vb2 + 2 * al * (1 - al) * cov;
          const double target = (1 - al) * std::sqrt(va2) + al * std::sqrt(vb2);  // eq. 4.3
          const double sd = std::sqrt(std::max(0.0, var));
          const double scale = sd > 1e-12 ? std::min(target / sd, kMaxScale) : 1.0;
          out.wa[c](x, y) = float(scale * (1 - al));
          out.wb[c](x, y) = float(scale * al);
          out.c[c](x, y) = float(mu * (1 - scale));
        }
  });
  return out;
}

PatchSourcePtr make_blend(PatchSourcePtr a, PatchSourcePtr b, BlendAxis axis, int overlap,
                          bool damping_correction, const std::string& cache_key) {
  if (!a || !b) throw Error("blend: missing patch");
  const bool x = axis == BlendAxis::X;
  const char* dim = x ? "wider" : "taller";
  const int ea = x ? a->width() : a->height(), eb = x ? b->width() : b->height();
  if (overlap < 1) throw Error("overlap " + std::to_string(overlap) + " must be at least 1 px");
  if (overlap > ea)
    throw Error("overlap " + std::to_string(overlap) + " is " + dim + " than patch a (" +
                std::to_string(ea) + " px)");
  if (overlap > eb)
    throw Error("overlap " + std::to_string(overlap) + " is " + dim + " than patch b (" +
                std::to_string(eb) + " px)");
  const int oa = x ? a->height() : a->width(), ob = x ? b->height() : b->width();
  if (oa != ob)
    throw Error(std::string("patches differ in ") + (x ? "height for an x" : "width for a y") +
                " blend: " + std::to_string(oa) + " vs " + std::to_string(ob));
  if (std::abs(a->fps() - b->fps()) > 1e-9 * std::max(a->fps(), b->fps()))
    throw Error("patches differ in fps: " + number_text(a->fps()) + " vs " + number_text(b->fps()));
  if (a->frames() < 1 || b->frames() < 1) throw Error("blend: a patch has no frames");
  const int t = std::min(a->frames(), b->frames());
  if (a->frames() > t) a = make_crop(a, 0, 0, a->width(), a->height(), 1, t);
  if (b->frames() > t) b = make_crop(b, 0, 0, b->width(), b->height(), 1, t);
  return std::make_shared<BlendSource>(std::move(a), std::move(b), axis, overlap,
                                       damping_correction, cache_key);
}

PatchSourcePtr make_blend_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "inputs", "axis", "overlap", "damping_correction"});
  const JsonView inputs = def.at("inputs");
  if (inputs.size() < 2) inputs.fail("expected at least two sources to blend");
  const std::string axis_s = def.string_or("axis", "x");
  if (axis_s != "x" && axis_s != "y") def.at("axis").fail("expected \"x\" or \"y\"");
  const BlendAxis axis = axis_s == "x" ? BlendAxis::X : BlendAxis::Y;
  const bool correct = def.boolean_or("damping_correction", true);
  const JsonView ov = def.at("overlap");
  if (ov.raw().is_array() && ov.size() != inputs.size() - 1)
    ov.fail("expected " + std::to_string(inputs.size() - 1) + " overlaps, one per join");
  PatchSourcePtr acc = ref(inputs.at(std::size_t(0)));
  const PatchSourcePtr first = acc;
  const std::string key = ref.cache_key(def);  // author/shot_cache.h
  for (std::size_t k = 1; k < inputs.size(); ++k) {
    const JsonView in_view = inputs.at(k);
    PatchSourcePtr next = ref(in_view);
    same_fps(in_view, *next, *first, "inputs[0]");
    const int across_a = axis == BlendAxis::X ? acc->height() : acc->width();
    const int across_b = axis == BlendAxis::X ? next->height() : next->width();
    if (across_a != across_b)
      in_view.fail(std::string(axis == BlendAxis::X ? "height " : "width ") +
                   std::to_string(across_b) + " differs from the " + std::to_string(across_a) +
                   " it joins (a blend along " + axis_s + " needs equal " +
                   (axis == BlendAxis::X ? "heights)" : "widths)"));
    const JsonView n_view = ov.raw().is_array() ? ov.at(k - 1) : ov;
    const int n = n_view.integer();
    const int along_a = axis == BlendAxis::X ? acc->width() : acc->height();
    const int along_b = axis == BlendAxis::X ? next->width() : next->height();
    const char* dim = axis == BlendAxis::X ? " wide" : " high";
    if (n < 1) n_view.fail("expected an overlap of at least 1 pixel, got " + std::to_string(n));
    if (n > along_b)
      n_view.fail(std::to_string(n) + " px is wider than inputs[" + std::to_string(k) + "] (" +
                  std::to_string(along_b) + " px" + dim + ")");
    if (n > along_a)
      n_view.fail(std::to_string(n) + " px is wider than the patch it joins (" +
                  std::to_string(along_a) + " px" + dim + ")");
    const std::string join_key = key.empty() ? key : key + "-" + std::to_string(k);
    acc = guarded(def, [&] { return make_blend(acc, next, axis, n, correct, join_key); });
  }
  return acc;
}

}  // namespace wc
