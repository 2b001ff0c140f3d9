// A cyclic shift of a patch's frames (see cyclic_shift.h).
#include "author/cyclic_shift.h"

#include "author/forwarding_source.h"

#include <string>
#include <utility>

#include "core/error.h"

namespace wc {
namespace {

class CyclicShiftSource final : public ForwardingSource {
 public:
  CyclicShiftSource(PatchSourcePtr src, int start)
      : ForwardingSource(std::move(src)), start_(start) {}

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    src_->frame_into(source_frame(t), out);
  }
  const PatchFrame& frame_view(int t, PatchFrame& scratch) const override {
    check_frame(t);
    return src_->frame_view(source_frame(t), scratch);
  }

 private:
  int source_frame(int t) const { return (start_ - 1 + t - 1) % src_->frames() + 1; }
  int start_;
};

}  // namespace

PatchSourcePtr make_cyclic_shift(PatchSourcePtr src, int start) {
  if (!src) throw Error("cyclic shift: missing patch");
  if (start < 1 || start > src->frames())
    throw Error("start frame " + std::to_string(start) + " is outside the patch's frames 1-" +
                std::to_string(src->frames()));
  return std::make_shared<CyclicShiftSource>(std::move(src), start);
}

PatchSourcePtr make_shift_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "start"});
  PatchSourcePtr in = ref(def.at("input"));
  const int start = def.at("start").integer(1, in->frames());
  return guarded(def, [&] { return make_cyclic_shift(in, start); });
}

}  // namespace wc
