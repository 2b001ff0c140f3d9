// The base of an operation whose frames have its input's size, count and frame rate (a shift
// of its frames, the global flow, a composite over a base): width, height, frames and fps are
// the input's; an operation that changes some of them (crop, stretch) overrides those.
#pragma once
#include <utility>

#include "core/patch_source.h"

namespace wc {

class ForwardingSource : public ComputedPatchSource {
 public:
  explicit ForwardingSource(PatchSourcePtr src) : src_(std::move(src)) {}
  int width() const override { return src_->width(); }
  int height() const override { return src_->height(); }
  int frames() const override { return src_->frames(); }
  double fps() const override { return src_->fps(); }

 protected:
  PatchSourcePtr src_;  // the input
};

}  // namespace wc
