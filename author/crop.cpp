// Cropping a patch in space and time (thesis Section 4.7: sub-regions of one reconstruction
// used as separate patches). Frame t is frame first+t-1 of the source, cut to the region.
#include "author/crop.h"

#include <algorithm>

#include "author/forwarding_source.h"
#include "core/error.h"
#include "core/parallel.h"

namespace wc {
namespace {

class CropSource final : public ForwardingSource {
 public:
  CropSource(PatchSourcePtr src, int x, int y, int w, int h, int first, int frames)
      : ForwardingSource(std::move(src)),
        x_(x),
        y_(y),
        w_(w),
        h_(h),
        first_(first),
        frames_(frames) {}

  int width() const override { return w_; }
  int height() const override { return h_; }
  int frames() const override { return frames_; }

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    auto scratch = pool_.acquire();
    const PatchFrame& in = src_->frame_view(first_ + t - 1, *scratch);
    resize_frame(out, w_, h_);
    parallel_for(0, h_, [&](int y0, int y1) {
      for (int c = 0; c < kPatchChannels; ++c)
        for (int y = y0; y < y1; ++y) {
          const float* r = channel(in, c).row(y_ + y) + x_;
          std::copy(r, r + w_, channel(out, c).row(y));
        }
    });
  }

  // A crop in time only passes the source's frames through without a copy.
  const PatchFrame& frame_view(int t, PatchFrame& scratch) const override {
    check_frame(t);
    if (x_ == 0 && y_ == 0 && w_ == src_->width() && h_ == src_->height())
      return src_->frame_view(first_ + t - 1, scratch);
    frame_into(t, scratch);
    return scratch;
  }

 private:
  int x_, y_, w_, h_, first_, frames_;
  FramePool pool_;
};

}  // namespace

PatchSourcePtr make_crop(PatchSourcePtr src, int x, int y, int w, int h, int first_frame,
                         int frames) {
  if (!src) throw Error("crop: missing patch");
  const int sw = src->width(), sh = src->height(), st = src->frames();
  const std::string size = size_text(sw, sh);
  if (w < 1 || h < 1) throw Error("crop size " + size_text(w, h) + " must be at least 1x1");
  if (x < 0 || y < 0 || x > sw - w || y > sh - h)
    throw Error("crop " + size_text(w, h) + " at " + std::to_string(x) + "," + std::to_string(y) +
                " does not fit the patch (" + size + " px)");
  if (first_frame < 1 || first_frame > st)
    throw Error("crop first frame " + std::to_string(first_frame) + " is outside the patch's " +
                "frames 1-" + std::to_string(st));
  if (frames < 0) throw Error("crop frame count " + std::to_string(frames) + " is negative");
  if (frames == 0) frames = st - first_frame + 1;
  if (first_frame + frames - 1 > st)
    throw Error("crop frames " + std::to_string(first_frame) + "-" +
                std::to_string(first_frame + frames - 1) + " go past the patch's last frame (" +
                std::to_string(st) + ")");
  return std::make_shared<CropSource>(std::move(src), x, y, w, h, first_frame, frames);
}

PatchSourcePtr make_crop_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "x", "y", "width", "height", "first_frame", "frames"});
  PatchSourcePtr in = ref(def.at("input"));
  const int x = def.at("x").integer(0, in->width() - 1);
  const int y = def.at("y").integer(0, in->height() - 1);
  const int w = def.has("width") ? def.at("width").integer(1, in->width() - x) : in->width() - x;
  const int h =
      def.has("height") ? def.at("height").integer(1, in->height() - y) : in->height() - y;
  const int f0 = def.has("first_frame") ? def.at("first_frame").integer(1, in->frames()) : 1;
  const int nf = def.has("frames") ? def.at("frames").integer(1, in->frames() - f0 + 1) : 0;
  return guarded(def, [&] { return make_crop(in, x, y, w, h, f0, nf); });
}

}  // namespace wc
