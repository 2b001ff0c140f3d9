// Global flow (thesis Section 4.4): a constant vector (u, v), pixels per frame, added to every
// grid point of the velocity field; heights, sfs and foam pass through.
#include "author/global_flow.h"

#include <cmath>

#include "author/forwarding_source.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/parallel.h"

namespace wc {
namespace {

class GlobalFlowSource final : public ForwardingSource {
 public:
  GlobalFlowSource(PatchSourcePtr src, float u, float v)
      : ForwardingSource(std::move(src)), u_(u), v_(v) {}

  void frame_into(int t, PatchFrame& out) const override {
    check_frame(t);
    src_->frame_into(t, out);
    const int w = out.width();
    parallel_for(0, out.rows(), [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        float* u = out.u.row(y);
        float* v = out.v.row(y);
        for (int x = 0; x < w; ++x) {
          u[x] += u_;
          v[x] += v_;
        }
      }
    });
  }

 private:
  float u_, v_;
};

}  // namespace

PatchSourcePtr make_global_flow(PatchSourcePtr src, double u, double v) {
  if (!src) throw Error("global flow: missing patch");
  if (!std::isfinite(u) || !std::isfinite(v)) {
    throw Error("global flow " + number_text(u) + "," + number_text(v) + " must be finite");
  }
  return std::make_shared<GlobalFlowSource>(std::move(src), float(u), float(v));
}

PatchSourcePtr make_global_flow_source(const JsonView& def, const SourceRef& ref) {
  def.allow_keys({"op", "input", "flow"});
  PatchSourcePtr in = ref(def.at("input"));
  const Vec2d f = json_vec2(def.at("flow"));
  return guarded(def, [&] { return make_global_flow(in, f.x, f.y); });
}

}  // namespace wc
