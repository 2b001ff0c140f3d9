// Retiming a patch to another frame rate (see retime.h).
#include "author/retime.h"

#include <algorithm>
#include <cmath>

#include "author/stretch.h"
#include "core/error.h"

namespace wc {

namespace {

// The time-stretched frames, labelled with the new rate.
class RetimeSource final : public PatchSource {
 public:
  RetimeSource(PatchSourcePtr stretched, double fps) : src_(std::move(stretched)), fps_(fps) {}
  int width() const override { return src_->width(); }
  int height() const override { return src_->height(); }
  int frames() const override { return src_->frames(); }
  double fps() const override { return fps_; }
  PatchFrame frame(int t) const override { return src_->frame(t); }
  void frame_into(int t, PatchFrame& out) const override { src_->frame_into(t, out); }
  const PatchFrame& frame_view(int t, PatchFrame& scratch) const override {
    return src_->frame_view(t, scratch);
  }

 private:
  PatchSourcePtr src_;
  double fps_;
};

// A looping source sampled round its loop: output frame t is source time (t - 1) T / T'
// (0-based), between source frames k and k + 1 (the last one's successor is the first).
class PeriodicRetimeSource final : public ComputedPatchSource {
 public:
  PeriodicRetimeSource(PatchSourcePtr src, int frames, double fps)
      : src_(std::move(src)), t_(frames), fps_(fps) {}
  int width() const override { return src_->width(); }
  int height() const override { return src_->height(); }
  int frames() const override { return t_; }
  double fps() const override { return fps_; }

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    const int T = src_->frames();
    const double step = double(T) / t_;  // source frames an output frame
    const double pos = (t - 1) * step;
    const int k = std::min(int(std::floor(pos)), T - 1);
    const float f = float(pos - k), g = 1.0f - f;
    auto s0 = pool_.acquire();
    auto s1 = pool_.acquire();
    const PatchFrame& A = src_->frame_view(k + 1, *s0);
    const PatchFrame& B = f > 0.0f ? src_->frame_view((k + 1) % T + 1, *s1) : A;
    resize_frame(out, width(), height());
    for (int c = 0; c < kPatchChannels; ++c) {
      // Velocities are pixels a frame: a frame now spans `step` source frames.
      const float gain = (c == 2 || c == 3) ? float(step) : 1.0f;
      const Field &a = channel(A, c), &b = channel(B, c);
      Field& o = channel(out, c);
      for (std::size_t i = 0; i < o.size(); ++i)
        o.data()[i] = gain * (g * a.data()[i] + f * b.data()[i]);
    }
  }

 private:
  PatchSourcePtr src_;
  int t_;
  double fps_;
  FramePool pool_;
};

}  // namespace

PatchSourcePtr make_retime(PatchSourcePtr src, double fps, bool periodic) {
  if (!(std::isfinite(fps) && fps > 0)) throw Error("retime: the frame rate must be positive");
  const double st = fps / src->fps();
  if (std::fabs(st - 1.0) < 1e-12) return src;
  if (periodic) {
    const int frames = int(std::lround(src->frames() * st));
    return std::make_shared<PeriodicRetimeSource>(std::move(src), frames, fps);
  }
  return std::make_shared<RetimeSource>(make_stretch(std::move(src), 1.0, 1.0, st), fps);
}

PatchSourcePtr make_retime_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "fps", "loop"});
  PatchSourcePtr in = ref(def.at("input"));
  const double fps = def.at("fps").number(1e-3, 1e4);
  if (std::lround(in->frames() * fps / in->fps()) < 2)
    def.at("fps").fail("leaves fewer than 2 frames of the input's " + std::to_string(in->frames()));
  const bool periodic = def.boolean_or("loop", false);
  return guarded(def, [&] { return make_retime(in, fps, periodic); });
}

}  // namespace wc
