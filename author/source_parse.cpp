#include "author/source_parse.h"

#include <cmath>

#include "core/field.h"
#include "core/limits.h"
#include "core/number_text.h"

namespace wc {

Vec2d json_vec2(const JsonView& v) {
  if (v.size() != 2) v.fail("expected [x, y]");
  return {v.at(std::size_t(0)).number(), v.at(std::size_t(1)).number()};
}

void same_fps(const JsonView& at, const PatchSource& s, const PatchSource& first,
              const std::string& first_name) {
  if (std::fabs(s.fps() - first.fps()) > 1e-9)
    at.fail("runs at " + number_text(s.fps()) + " fps, " + first_name + " at " +
            number_text(first.fps()) + " fps (patches combined together must share a frame rate)");
}

void check_frame_memory(const JsonView& def, double w, double h) {
  const std::string need = memory_shortfall(w * h * kSourceBytesPerPixel);
  if (!need.empty())
    def.fail("a " + size_text(std::llround(w), std::llround(h)) + " frame " + need);
}

}  // namespace wc
