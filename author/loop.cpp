// Seamless looping (thesis Section 4.3, Figure 4.9). The first K frames are laid over the last
// K and blended into them: output frame t is source frame K + t for t <= T - 2K; the last K
// output frames, i = t - (T - 2K) in 1..K, blend the end block A (source frames T - K..T) into
// the start block B (source frames 1..K) at the seam's place i (author/loop_profile.h: A at time
// s_i, B at time r_i, theta_i; the spherical interpolation of the normalised frames, rescaled
// about its spatial mean so its spatial standard deviation is (1 - theta) sigma_A +
// theta sigma_B, eqs. 4.1-4.5 with (x, y) replaced by t and the statistics taken over x and y;
// s_i = r_i = i and theta_i = i/K is the thesis's blend). The last output frame is source frame
// K, the first is K + 1: played in a loop the motion continues without a jump.
#include "author/loop.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "author/crop.h"
#include "author/loop_profile.h"
#include "author/shot_cache.h"
#include "core/error.h"
#include "core/parallel.h"

namespace wc {
namespace {

// Spatial means and covariances of one channel of the (up to) four frames of a blended frame,
// rows in parallel, added up in row order.
SeamFrameStats frame_stats(const Field* const f[4]) {
  const int w = f[0]->width(), h = f[0]->height();
  struct Sums {
    double s[4] = {0, 0, 0, 0};
    double p[4][4] = {};
  };
  std::vector<Sums> rows(static_cast<std::size_t>(h));
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* r[4] = {f[0]->row(y), f[1]->row(y), f[2]->row(y), f[3]->row(y)};
      Sums s;
      for (int x = 0; x < w; ++x)
        for (int a = 0; a < 4; ++a) {
          const double va = r[a][x];
          s.s[a] += va;
          for (int b = a; b < 4; ++b) s.p[a][b] += va * r[b][x];
        }
      rows[std::size_t(y)] = s;
    }
  });
  Sums t;
  for (const auto& s : rows)
    for (int a = 0; a < 4; ++a) {
      t.s[a] += s.s[a];
      for (int b = a; b < 4; ++b) t.p[a][b] += s.p[a][b];
    }
  const double n = double(w) * h;
  SeamFrameStats st;
  for (int a = 0; a < 4; ++a) st.m[a] = t.s[a] / n;
  for (int a = 0; a < 4; ++a)
    for (int b = a; b < 4; ++b) st.c[a][b] = st.c[b][a] = t.p[a][b] / n - st.m[a] * st.m[b];
  for (int a = 0; a < 4; ++a) st.c[a][a] = std::max(0.0, st.c[a][a]);
  return st;
}

class LoopSource final : public ComputedPatchSource {
 public:
  LoopSource(PatchSourcePtr src, int k, LoopChoice c = {})
      : src_(std::move(src)), k_(k), choice_(c) {}
  const LoopChoice& choice() const { return choice_; }

  int width() const override { return src_->width(); }
  int height() const override { return src_->height(); }
  int frames() const override { return src_->frames() - k_; }
  double fps() const override { return src_->fps(); }

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    const int plain = src_->frames() - 2 * k_;
    if (t <= plain) return src_->frame_into(k_ + t, out);
    const int i = t - plain;
    const SeamFrames sf = seam_frames(src_->frames(), k_, seam().place(i));
    std::vector<FramePool::Lease> scratch;
    scratch.reserve(4);
    const PatchFrame* fr[4];
    for (int n = 0; n < 4; ++n) {
      int same = 0;
      while (same < n && sf.frame[same] != sf.frame[n]) ++same;
      if (same < n) {
        fr[n] = fr[same];
        continue;
      }
      scratch.push_back(pool_.acquire());
      fr[n] = &src_->frame_view(sf.frame[n], *scratch.back());
    }
    const int w = width(), h = height();
    resize_frame(out, w, h);
    for (int c = 0; c < kPatchChannels; ++c) {
      const Field* const f[4] = {&channel(*fr[0], c), &channel(*fr[1], c), &channel(*fr[2], c),
                                 &channel(*fr[3], c)};
      const SeamFrameStats st = frame_stats(f);
      const SeamWeights k = seam_weights(st, sf.fa, sf.fb, seam().place(i).theta);
      float wt[4];
      double cc = k.mu;
      for (int n = 0; n < 4; ++n) wt[n] = float(k.w[n]), cc -= k.w[n] * st.m[n];
      const bool foam = c == kFoamChannel;
      Field& o = channel(out, c);
      parallel_for(0, h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* r[4] = {f[0]->row(y), f[1]->row(y), f[2]->row(y), f[3]->row(y)};
          float* ro = o.row(y);
          for (int x = 0; x < w; ++x)
            ro[x] =
                wt[0] * r[0][x] + wt[1] * r[1][x] + wt[2] * r[2][x] + wt[3] * r[3][x] + float(cc);
          if (foam)
            for (int x = 0; x < w; ++x) ro[x] = std::clamp(ro[x], 0.0f, 1.0f);
        }
      });
    }
  }

  // The seam's speed and profile (author/loop_profile.h), made on first use.
  const LoopSeam& seam() const {
    std::call_once(seam_once_, [&] { seam_ = loop_seam(*src_, k_); });
    return seam_;
  }

 private:
  PatchSourcePtr src_;
  int k_;
  LoopChoice choice_;
  FramePool pool_;
  mutable std::once_flag seam_once_;
  mutable LoopSeam seam_;
};
}  // namespace

PatchSourcePtr make_loop(PatchSourcePtr src, int K) {
  if (!src) throw Error("loop: missing patch");
  const int t = src->frames();
  if (K < 1) throw Error("loop overlap " + std::to_string(K) + " must be at least 1 frame");
  if (2 * K > t)
    throw Error("loop overlap " + std::to_string(K) + " frames is more than half the patch's " +
                std::to_string(t) + " frames");
  LoopChoice c;
  c.length = t;
  c.overlap = K;
  return std::make_shared<LoopSource>(std::move(src), K, c);
}

PatchSourcePtr make_chosen_loop(PatchSourcePtr src, const LoopChoice& c) {
  if (!src) throw Error("loop: missing patch");
  const int t = src->frames();
  if (c.start < 1 || c.length < 2 || c.start + c.length - 1 > t)
    throw Error("loop frames " + std::to_string(c.start) + "-" +
                std::to_string(c.start + c.length - 1) + " are outside the patch's frames 1-" +
                std::to_string(t));
  if (c.overlap < 1 || 2 * c.overlap > c.length)
    throw Error("loop overlap " + std::to_string(c.overlap) + " frames is more than half the " +
                std::to_string(c.length) + " frames looped");
  if (c.start != 1 || c.length != t)
    src = make_crop(src, 0, 0, src->width(), src->height(), c.start, c.length);
  return std::make_shared<LoopSource>(std::move(src), c.overlap, c);
}

const LoopChoice* chosen_loop_of(const PatchSource& s) {
  const auto* l = dynamic_cast<const LoopSource*>(&s);
  return l ? &l->choice() : nullptr;
}

PatchSourcePtr make_loop_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "overlap", "min_frames"});
  PatchSourcePtr in = ref(def.at("input"));
  const int T = in->frames();
  if (T < 2) def.at("input").fail("a loop needs at least 2 frames");
  const JsonView ov = def.at("overlap");
  if (!ov.raw().is_string() && !ov.raw().is_array()) {
    if (def.has("min_frames"))
      def.at("min_frames").fail("only with an automatic overlap (\"auto\" or [min, max])");
    const int k = ov.integer(1, T / 2);
    return guarded(def, [&] { return make_loop(in, k); });
  }
  // Automatic loop points (author/loop_points.h): the seam of least cost.
  LoopSearch q;
  if (ov.raw().is_string()) {
    if (ov.string() != "auto") ov.fail("expected a number of frames, \"auto\" or [min, max]");
    q.min_overlap = std::max(1, int(std::lround(T / 10.0)));
    q.max_overlap = std::max(q.min_overlap, T / 4);
  } else {
    if (ov.size() != 2) ov.fail("expected [min, max] frames");
    q.min_overlap = ov.at(std::size_t(0)).integer(1, T / 2);
    q.max_overlap = ov.at(std::size_t(1)).integer(q.min_overlap, T / 2);
  }
  q.min_frames = def.has("min_frames") ? def.at("min_frames").integer(1, T - 1) : (T + 1) / 2;
  const std::string key = ref.cache_key(def);  // author/shot_cache.h
  return guarded(def, [&] {
    return make_chosen_loop(
        in, cached_loop_choice(key, [&] { return choose_loop(FrameDistances(*in), q); }));
  });
}

}  // namespace wc
