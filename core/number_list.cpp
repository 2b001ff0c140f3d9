// Comma-separated numbers (see number_list.h).
#include "core/number_list.h"

#include <charconv>
#include <cmath>

namespace wc {

namespace {

// Splits text at the commas and hands each part to parse(part, out), which appends its value
// or returns false.
template <typename T, typename F>
bool parse_list(const std::string& text, std::vector<T>& out, F parse) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (part.empty() || !parse(part, out)) return false;
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

}  // namespace

bool parse_int_list(const std::string& text, std::vector<int>& out) {
  return parse_list(text, out, [](const std::string& part, std::vector<int>& o) {
    int v = 0;
    if (part.size() > 9) return false;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    if (r.ec != std::errc() || r.ptr != part.data() + part.size() || v < 0) return false;
    o.push_back(v);
    return true;
  });
}

bool parse_number_list(const std::string& text, std::vector<double>& out) {
  return parse_list(text, out, [](const std::string& part, std::vector<double>& o) {
    double v = 0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    if (r.ec != std::errc() || r.ptr != part.data() + part.size() || !std::isfinite(v))
      return false;
    o.push_back(v);
    return true;
  });
}

}  // namespace wc
