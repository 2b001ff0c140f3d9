// photoreal: full path tracing with every surface's own material (the water's dielectric with
// absorption and its foam layer, the set's and objects' OBJ materials, the ground's colour).
#include "render/style.h"

namespace wc {

namespace {
class Photoreal final : public Style {
 public:
  StyleKind kind() const override { return StyleKind::PathTraced; }
  bool low_discrepancy() const override { return true; }
};
}  // namespace

std::unique_ptr<Style> make_style_photoreal() {
  return std::make_unique<Photoreal>();
}

}  // namespace wc
