#include "apps/flag_parse.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace wc::app {

namespace {

// The whole of `text` as a finite T, with an optional leading '+'.
template <class T>
bool whole(const std::string& text, T& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const char* begin = text.data() + (text[0] == '+' && text.size() > 1 ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  if (ec != std::errc() || ptr != end) return false;
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(out);
  return true;
}

}  // namespace

double parse_number(const std::string& flag, const std::string& text) {
  double v = 0;
  if (!whole(text, v)) throw UsageError(flag + ": '" + text + "' is not a number");
  return v;
}

float parse_float(const std::string& flag, const std::string& text, float min, bool min_open,
                  const char* what) {
  float v = 0;
  if (!whole(text, v) || !(min_open ? v > min : v >= min))
    throw UsageError(flag + " '" + text + "': expected " + what);
  return v;
}

int parse_int(const std::string& flag, const std::string& text) {
  int v = 0;
  if (whole(text, v)) return v;
  long double big = 0;  // a whole number too large for an int: say so, not "not an integer"
  if (whole(text, big) && big == std::floor(big) && text.find_first_of(".eE") == std::string::npos)
    throw UsageError(flag + ": '" + text + "' is out of range (-2147483648 to 2147483647)");
  throw UsageError(flag + ": '" + text + "' is not an integer");
}

int parse_int(const std::string& flag, const std::string& text, int min, int max) {
  int v = 0;
  if (!whole(text, v) || v < min || v > max)
    throw UsageError(flag + " '" + text + "': expected a whole number from " + std::to_string(min) +
                     " to " + std::to_string(max));
  return v;
}

void parse_light(const std::string& flag, const std::string& text, SfsParams& p) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ',')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  double v[3];
  if (parts.size() != 3 || !whole(parts[0], v[0]) || !whole(parts[1], v[1]) ||
      !whole(parts[2], v[2]))
    throw UsageError(flag + " '" + text + "': expected three numbers Sx,Sy,Sz");
  if (v[0] == 0 && v[1] == 0 && v[2] == 0)
    throw UsageError(flag + " '" + text + "': the light direction must not be zero");
  if (v[2] == 0)
    throw UsageError(flag + " '" + text + "': Sz must not be 0 (ps = Sx/Sz, qs = Sy/Sz)");
  p.sx = float(v[0]);
  p.sy = float(v[1]);
  p.sz = float(v[2]);
}

}  // namespace wc::app
