// Circular resampling of a patch, eqs. 4.21–4.26 as read in ../shared/docs/method.md (see
// circular_resample.h).
#include "author/circular_resample.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/number_text.h"
#include "core/parallel.h"

namespace wc {

int circular_rows(const CircularSpec& s) {
  return int(std::lround(s.radius)) + 1;
}

int circular_segments(const CircularSpec& s) {
  return s.segments > 0 ? s.segments : std::max(8, int(std::lround(2 * M_PI * s.radius)));
}

bool circle_fits(const CircularSpec& s, int w, int h) {
  const double eps = 1e-9;
  return s.radius >= 1 && s.cx - s.radius >= -eps && s.cy - s.radius >= -eps &&
         s.cx + s.radius <= w - 1 + eps && s.cy + s.radius <= h - 1 + eps;
}

PatchFrame circular_resample(const PatchFrame& src, const CircularSpec& s) {
  PatchFrame out;
  circular_resample_into(src, s, out);
  return out;
}

void circular_resample_into(const PatchFrame& src, const CircularSpec& s, PatchFrame& out) {
  if (!circle_fits(s, src.width(), src.rows()))
    throw Error("circular resampling: the disc at (" + std::to_string(s.cx) + ", " +
                std::to_string(s.cy) + ") of radius " + std::to_string(s.radius) +
                " does not fit the " + size_text(src.width(), src.rows()) + " patch");
  const int S = circular_segments(s), N = circular_rows(s);
  resize_frame(out, S, N);
  std::vector<double> cs(S), sn(S);
  for (int i = 0; i < S; ++i) {
    cs[i] = std::cos(2 * M_PI * i / S);
    sn[i] = std::sin(2 * M_PI * i / S);
  }
  parallel_for(0, N, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      const double r = s.radius * j / (N - 1);
      for (int i = 0; i < S; ++i) {
        // Eq. 4.21: the rectangle sampled at (r cos θ + xc, r sin θ + yc).
        const float x = float(s.cx + r * cs[i]), y = float(s.cy + r * sn[i]);
        out.height(i, j) = src.height.sample(x, y);
        out.sfs(i, j) = src.sfs.sample(x, y);
        out.foam(i, j) = src.foam.sample(x, y);
        // Eqs. 4.22–4.26 (method.md): a projected on the radial and tangential directions.
        const double a_u = src.u.sample(x, y), a_v = src.v.sample(x, y);
        out.v(i, j) = float(a_u * cs[i] + a_v * sn[i]);   // radial
        out.u(i, j) = float(-a_u * sn[i] + a_v * cs[i]);  // tangential
      }
    }
  });
}

namespace {

class CircularSource : public ComputedPatchSource {
 public:
  CircularSource(PatchSourcePtr src, CircularSpec s) : src_(std::move(src)), s_(s) {
    if (!circle_fits(s_, src_->width(), src_->height()))
      throw Error("circular resampling: the disc does not fit the " +
                  size_text(src_->width(), src_->height()) + " patch");
  }
  int width() const override { return circular_segments(s_); }
  int height() const override { return circular_rows(s_); }
  int frames() const override { return src_->frames(); }
  double fps() const override { return src_->fps(); }
  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    FramePool::Lease scratch = pool_.acquire();
    circular_resample_into(src_->frame_view(t, *scratch), s_, out);
  }

 private:
  PatchSourcePtr src_;
  FramePool pool_;
  CircularSpec s_;
};

}  // namespace

PatchSourcePtr make_circular(PatchSourcePtr src, const CircularSpec& s) {
  return std::make_shared<CircularSource>(std::move(src), s);
}

PatchSourcePtr make_circular_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "centre", "radius", "segments"});
  PatchSourcePtr in = ref(def.at("input"));
  CircularSpec cs;
  const Vec2d c = json_vec2(def.at("centre"));
  cs.cx = c.x, cs.cy = c.y;
  cs.radius = def.at("radius").number(1, 1 << 15);
  cs.segments = def.has("segments") ? def.at("segments").integer(8, 1 << 16) : 0;
  if (!circle_fits(cs, in->width(), in->height()))
    def.at("radius").fail("a disc of radius " + number_text(cs.radius) + " at (" +
                          number_text(cs.cx) + ", " + number_text(cs.cy) + ") does not fit the " +
                          size_text(in->width(), in->height()) + " input");
  return guarded(def, [&] { return make_circular(in, cs); });
}

}  // namespace wc
