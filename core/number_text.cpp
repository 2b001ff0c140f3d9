#include "core/number_text.h"

#include <charconv>
#include <cmath>

namespace wc {

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (v == 0) return "0";  // also -0
  char buf[64];
  // Whole numbers below 2^53 (every one exactly representable) without an exponent; the
  // rest in the shortest round-trip form, fixed or scientific as printf's %g would choose.
  const bool whole = std::fabs(v) < 9007199254740992.0 && v == std::trunc(v);
  const auto r = whole ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                       : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return std::string(buf, r.ptr);
}

}  // namespace wc
