// Retiming a patch to another frame rate (see retime.h).
#include "author/retime.h"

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

}  // namespace

PatchSourcePtr make_retime(PatchSourcePtr src, double fps) {
  if (!(std::isfinite(fps) && fps > 0)) throw Error("retime: the frame rate must be positive");
  const double st = fps / src->fps();
  if (std::fabs(st - 1.0) < 1e-12) return src;
  return std::make_shared<RetimeSource>(make_stretch(std::move(src), 1.0, 1.0, st), fps);
}

PatchSourcePtr make_retime_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "fps"});
  PatchSourcePtr in = ref(def.at("input"));
  const double fps = def.at("fps").number(1e-3, 1e4);
  if (std::lround(in->frames() * fps / in->fps()) < 2)
    def.at("fps").fail("leaves fewer than 2 frames of the input's " + std::to_string(in->frames()));
  return guarded(def, [&] { return make_retime(in, fps); });
}

}  // namespace wc
