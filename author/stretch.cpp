// Stretching a patch in space and time (thesis Section 4.7, the waterfall's lower section):
// bilinear resampling in x and y, linear interpolation between frames. The first and last
// samples of every axis stay in place: output index i maps to source coordinate
// i (n - 1) / (n' - 1). Velocities are displacements per frame in pixels, so u scales with
// the x stretch and v with the y stretch as applied, both divided by the time stretch.
#include "author/stretch.h"

#include <algorithm>
#include <cmath>

#include "author/forwarding_source.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/parallel.h"

namespace wc {
namespace {

// Source sample positions of one axis: index i0[i] and weight f[i] of the next sample.
struct AxisMap {
  std::vector<int> i0;
  std::vector<float> f;
  double scale = 1.0;  // output samples per source sample, as applied
};

AxisMap axis_map(int n, int n_out, double nominal) {
  AxisMap m;
  m.i0.resize(static_cast<std::size_t>(n_out));
  m.f.resize(static_cast<std::size_t>(n_out));
  const double step = (n > 1 && n_out > 1) ? double(n - 1) / (n_out - 1) : 0.0;
  m.scale = (n > 1 && n_out > 1) ? 1.0 / step : nominal;
  for (int i = 0; i < n_out; ++i) {
    const double s = std::min(i * step, double(n - 1));
    const int k = std::min(int(std::floor(s)), std::max(n - 2, 0));
    m.i0[i] = k;
    m.f[i] = n > 1 ? float(s - k) : 0.0f;
  }
  return m;
}

class StretchSource final : public ForwardingSource {
 public:
  StretchSource(PatchSourcePtr src, int w, int h, int t, double sx, double sy, double st)
      : ForwardingSource(std::move(src)),
        w_(w),
        h_(h),
        t_(t),
        mx_(axis_map(src_->width(), w, sx)),
        my_(axis_map(src_->height(), h, sy)),
        mt_(axis_map(src_->frames(), t, st)) {}

  int width() const override { return w_; }
  int height() const override { return h_; }
  int frames() const override { return t_; }

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    const int k = mt_.i0[t - 1];
    const float ft = mt_.f[t - 1], gt = 1.0f - ft;
    auto s0 = pool_.acquire();
    auto s1 = pool_.acquire();
    const PatchFrame& A = src_->frame_view(k + 1, *s0);
    const PatchFrame& B = ft > 0.0f ? src_->frame_view(k + 2, *s1) : A;
    resize_frame(out, w_, h_);
    const float ku = float(mx_.scale / mt_.scale), kv = float(my_.scale / mt_.scale);
    const int sw = src_->width();
    parallel_for(0, h_, [&](int y0, int y1) {
      std::vector<float> row(static_cast<std::size_t>(sw));  // a source row, lerped in y and time
      for (int c = 0; c < kPatchChannels; ++c) {
        const float gain = c == 2 ? ku : c == 3 ? kv : 1.0f;
        for (int y = y0; y < y1; ++y) {
          const int j = my_.i0[y];
          const int j1 = std::min(j + 1, src_->height() - 1);
          const float fy = my_.f[y], gy = 1.0f - fy;
          // Linear in time, then in y: one source row.
          float* r = row.data();
          const float *a0 = channel(A, c).row(j), *a1 = channel(A, c).row(j1);
          const float *b0 = channel(B, c).row(j), *b1 = channel(B, c).row(j1);
          for (int x = 0; x < sw; ++x) {
            const float a = gy * a0[x] + fy * a1[x];
            const float b = gy * b0[x] + fy * b1[x];
            r[x] = gt * a + ft * b;
          }
          // Then in x.
          float* o = channel(out, c).row(y);
          for (int x = 0; x < w_; ++x) {
            const int i = mx_.i0[x];
            const int i1 = std::min(i + 1, sw - 1);
            const float fx = mx_.f[x];
            o[x] = gain * ((1.0f - fx) * r[i] + fx * r[i1]);
          }
        }
      }
    });
  }

 private:
  int w_, h_, t_;
  AxisMap mx_, my_, mt_;
  FramePool pool_;
};

int stretched(const char* what, int n, double f, const char* unit, double limit) {
  if (!std::isfinite(f) || f <= 0)
    throw Error(std::string("stretch ") + what + " factor " + number_text(f) + " must be positive");
  const double r = std::round(n * f);
  if (r < 1)
    throw Error(std::string("stretch ") + what + " factor " + number_text(f) + " leaves " +
                std::to_string(int(r)) + " " + unit + " of " + std::to_string(n));
  if (r > limit)
    throw Error(std::string("stretch ") + what + " factor " + number_text(f) + " makes " +
                number_text(r) + " " + unit + ", more than " + number_text(limit));
  return int(r);
}

}  // namespace

PatchSourcePtr make_stretch(PatchSourcePtr src, double sx, double sy, double st) {
  if (!src) throw Error("stretch: missing patch");
  const int w = stretched("x", src->width(), sx, "px", 32768);
  const int h = stretched("y", src->height(), sy, "px", 32768);
  const int t = stretched("time", src->frames(), st, "frames", 1 << 20);
  return std::make_shared<StretchSource>(std::move(src), w, h, t, sx, sy, st);
}

PatchSourcePtr make_stretch_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "x", "y", "time"});
  PatchSourcePtr in = ref(def.at("input"));
  const double sx = def.has("x") ? def.at("x").number(1e-3, 1e3) : 1.0;
  const double sy = def.has("y") ? def.at("y").number(1e-3, 1e3) : 1.0;
  const double st = def.has("time") ? def.at("time").number(1e-3, 1e3) : 1.0;
  check_frame_memory(def, std::round(in->width() * sx), std::round(in->height() * sy));
  return guarded(def, [&] { return make_stretch(in, sx, sy, st); });
}

}  // namespace wc
