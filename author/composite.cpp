// Compositing a patch inside another (thesis Section 4.1, Figures 4.4-4.5). Gradient mode:
// alpha from eq. 4.6, alpha = |p - e| / |c - e| with e where the ray from the centre c through
// p leaves the placed patch, i.e. alpha = 1 - max(|dx| / ex, |dy| / ey) with d = p - c and ex,
// ey the distances from c to the border on the side of p; then eq. 4.1 with the damping
// correction of eqs. 4.3-4.5 (the same per-pixel weights as the blend). Additive mode (the hot
// springs scene, Section 4.7): the placed patch's values are added to the base, weighted by
// the same square gradient (min(1, alpha / blend)), so the addition fades in from zero at the
// footprint's border instead of starting with a step.
#include "author/composite.h"

#include <algorithm>
#include <cmath>

#include "author/blend.h"
#include "author/crop.h"
#include "author/forwarding_source.h"
#include "author/shot_cache.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/parallel.h"

namespace wc {
namespace {

class CompositeSource final : public ForwardingSource {
 public:
  CompositeSource(PatchSourcePtr base, PatchSourcePtr inner, int x, int y, CompositeMode mode,
                  double cx, double cy, double gain, double blend, std::string cache_key)
      : ForwardingSource(std::move(base)),
        inner_(std::move(inner)),
        x_(x),
        y_(y),
        mode_(mode),
        cx_(cx),
        cy_(cy),
        gain_(float(gain)),
        blend_(blend),
        cache_key_(std::move(cache_key)) {
    if (mode_ == CompositeMode::Additive)
      fade_ = composite_weight(inner_->width(), inner_->height(), cx_, cy_, blend_);
  }

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    const BlendWeights* wt = mode_ == CompositeMode::Gradient ? &weights() : nullptr;
    auto si = pool_.acquire();
    src_->frame_into(t, out);  // the base
    const PatchFrame& I = inner_->frame_view(t, *si);
    const int iw = inner_->width(), ih = inner_->height();
    parallel_for(0, ih, [&](int y0, int y1) {
      for (int c = 0; c < kPatchChannels; ++c) {
        const bool foam = c == kFoamChannel;
        for (int y = y0; y < y1; ++y) {
          float* o = channel(out, c).row(y_ + y) + x_;
          const float* in = channel(I, c).row(y);
          if (wt) {
            const float* wa = wt->wa[c].row(y);
            const float* wb = wt->wb[c].row(y);
            const float* cc = wt->c[c].row(y);
            for (int x = 0; x < iw; ++x) o[x] = wa[x] * o[x] + wb[x] * in[x] + cc[x];
          } else {
            const float* w = fade_.row(y);
            for (int x = 0; x < iw; ++x) o[x] += gain_ * w[x] * in[x];
          }
          if (foam)
            for (int x = 0; x < iw; ++x) o[x] = std::clamp(o[x], 0.0f, 1.0f);
        }
      }
    });
  }

 private:
  const BlendWeights& weights() const {
    std::call_once(once_, [this] {
      const int iw = inner_->width(), ih = inner_->height();
      weights_ = cached_blend_weights(cache_key_, iw, ih, [&] {  // author/shot_cache.h
        return corrected_blend_weights(*src_, Region{x_, y_, iw, ih}, *inner_, Region{0, 0, iw, ih},
                                       composite_weight(iw, ih, cx_, cy_, blend_), frames(), true);
      });
    });
    return weights_;
  }

  PatchSourcePtr inner_;  // over the base (src_)
  int x_, y_;
  CompositeMode mode_;
  double cx_, cy_;
  float gain_;
  double blend_;
  std::string cache_key_;
  Field fade_;  // additive: the weight of the added patch
  FramePool pool_;
  mutable std::once_flag once_;
  mutable BlendWeights weights_;
};

}  // namespace

Field square_gradient(int w, int h, double cx, double cy) {
  Field a(w, h);
  const double px = cx * (w - 1), py = cy * (h - 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x - px, dy = y - py;
      const double ex = dx >= 0 ? (w - 1) - px : px;  // distance from c to the border beyond p
      const double ey = dy >= 0 ? (h - 1) - py : py;
      const double rx = ex > 0 ? std::abs(dx) / ex : 0.0;
      const double ry = ey > 0 ? std::abs(dy) / ey : 0.0;
      a(x, y) = float(std::clamp(1.0 - std::max(rx, ry), 0.0, 1.0));
    }
  return a;
}

Field composite_weight(int w, int h, double cx, double cy, double blend) {
  Field a = square_gradient(w, h, cx, cy);
  if (blend < 1)
    for (std::size_t k = 0; k < a.size(); ++k)
      a.data()[k] = std::min(1.0f, float(a.data()[k] / blend));
  return a;
}

PatchSourcePtr make_composite(PatchSourcePtr base, PatchSourcePtr inner, int x, int y,
                              CompositeMode mode, double cx, double cy, double gain, double blend,
                              const std::string& cache_key) {
  if (!base || !inner) throw Error("composite: missing patch");
  const int bw = base->width(), bh = base->height(), iw = inner->width(), ih = inner->height();
  if (x < 0 || y < 0 || x + iw > bw || y + ih > bh)
    throw Error("composite: the placed patch (" + size_text(iw, ih) + " at " + std::to_string(x) +
                "," + std::to_string(y) + ") does not lie inside the base (" + size_text(bw, bh) +
                " px)");
  if (std::abs(base->fps() - inner->fps()) > 1e-9 * std::max(base->fps(), inner->fps()))
    throw Error("patches differ in fps: " + number_text(base->fps()) + " vs " +
                number_text(inner->fps()));
  if (!(cx > 0 && cx < 1) || !(cy > 0 && cy < 1))
    throw Error("composite centre " + number_text(cx) + "," + number_text(cy) +
                " must lie inside the placed patch (fractions in (0, 1))");
  if (!std::isfinite(gain)) throw Error("composite gain " + number_text(gain) + " must be finite");
  if (!(blend > 0 && blend <= 1))
    throw Error("composite blend " + number_text(blend) +
                " must lie in (0, 1] (a fraction of the way "
                "from the border to the centre)");
  if (base->frames() < 1 || inner->frames() < 1) throw Error("composite: a patch has no frames");
  const int t = std::min(base->frames(), inner->frames());
  if (base->frames() > t) base = make_crop(base, 0, 0, bw, bh, 1, t);
  if (inner->frames() > t) inner = make_crop(inner, 0, 0, iw, ih, 1, t);
  return std::make_shared<CompositeSource>(std::move(base), std::move(inner), x, y, mode, cx, cy,
                                           gain, blend, cache_key);
}

PatchSourcePtr make_composite_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "base", "inner", "x", "y", "mode", "centre", "gain", "blend"});
  PatchSourcePtr base = ref(def.at("base"));
  PatchSourcePtr inner = ref(def.at("inner"));
  same_fps(def.at("inner"), *inner, *base, "base");
  if (inner->width() > base->width() || inner->height() > base->height())
    def.at("inner").fail(size_text(inner->width(), inner->height()) +
                         " does not fit inside the base (" +
                         size_text(base->width(), base->height()) + ")");
  const int x = def.at("x").integer(0, base->width() - inner->width());
  const int y = def.at("y").integer(0, base->height() - inner->height());
  const std::string mode_s = def.string_or("mode", "gradient");
  if (mode_s != "gradient" && mode_s != "additive")
    def.at("mode").fail("expected \"gradient\" or \"additive\"");
  Vec2d c{0.5, 0.5};
  if (def.has("centre")) {
    c = json_vec2(def.at("centre"));
    if (!(c.x > 0 && c.x < 1 && c.y > 0 && c.y < 1))
      def.at("centre").fail("expected fractions of the inner patch in (0, 1)");
  }
  const double gain = def.has("gain") ? def.at("gain").number(-100, 100) : 1.0;
  const double blend = def.has("blend") ? def.at("blend").number(0.01, 1) : 1.0;
  const CompositeMode mode =
      mode_s == "gradient" ? CompositeMode::Gradient : CompositeMode::Additive;
  const std::string key = ref.cache_key(def);  // author/shot_cache.h
  return guarded(
      def, [&] { return make_composite(base, inner, x, y, mode, c.x, c.y, gain, blend, key); });
}

}  // namespace wc
