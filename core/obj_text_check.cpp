#include "core/obj_text_check.h"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace wc {

namespace {

bool space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// The whitespace-separated words of a line.
std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && space(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !space(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// Calls f(line_number, line) for each line of text, a trailing '\' joining the next.
template <class F>
void each_line(const std::string& text, F f) {
  std::size_t b = 0;
  int n = 0;
  std::string joined;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    ++n;
    std::string line = text.substr(b, e - b);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line.back() == '\\') {
      line.pop_back();
      joined += line;
    } else {
      f(n, joined + line);
      joined.clear();
    }
    if (e == text.size()) break;
    b = e + 1;
  }
}

bool finite_float(const std::string& w) {
  const char* b = w.data() + (w[0] == '+' ? 1 : 0);
  double v = 0;
  const auto [p, ec] = std::from_chars(b, w.data() + w.size(), v);
  return ec == std::errc() && p == w.data() + w.size() && std::isfinite(v) &&
         std::fabs(v) <= FLT_MAX;
}

// An index as written ("7", "-3"); false when it is not a whole number.
bool index_of(const std::string& w, long& out) {
  const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), out);
  return ec == std::errc() && p == w.data() + w.size();
}

}  // namespace

void check_obj_text(const std::string& text, const std::string& name) {
  long nv = 0, nt = 0, nn = 0;  // vertices, texture coordinates, normals so far
  each_line(text, [&](int n, const std::string& line) {
    const std::vector<std::string> w = words(line);
    if (w.empty()) return;
    const std::string& k = w[0];
    const std::string at = name + ": line " + std::to_string(n) + ": ";
    if (k == "v" || k == "vn" || k == "vt") {
      // v x y z [w | r g b]; vn x y z; vt u [v [w]]: the coordinates tinyobjloader reads.
      const std::size_t need = k == "vt" ? 1 : 3;
      if (w.size() < need + 1)
        throw Error(at + "'" + k + "' needs " + std::to_string(need) + " coordinate(s)");
      const std::size_t last =
          k == "v" ? std::min<std::size_t>(w.size(), 7) : std::min<std::size_t>(w.size(), 4);
      for (std::size_t i = 1; i < last; ++i)
        if (!finite_float(w[i]))
          throw Error(at + "coordinate '" + w[i] + "' is not a finite number");
      (k == "v" ? nv : k == "vt" ? nt : nn) += 1;
      return;
    }
    if (k != "f" && k != "l" && k != "p") return;
    for (std::size_t i = 1; i < w.size(); ++i) {
      // v, v/t, v//n, v/t/n
      const std::string& c = w[i];
      const long count[3] = {nv, nt, nn};
      const char* what[3] = {"vertex", "texture coordinate", "normal"};
      std::size_t b = 0;
      for (int part = 0; part < 3 && b <= c.size(); ++part) {
        std::size_t e = c.find('/', b);
        if (e == std::string::npos) e = c.size();
        const std::string s = c.substr(b, e - b);
        b = e + 1;
        if (s.empty()) continue;
        long idx = 0;
        if (!index_of(s, idx)) throw Error(at + what[part] + " index '" + s + "' is not a number");
        if (idx == 0) throw Error(at + what[part] + " index 0 (OBJ indices start at 1)");
        if (idx < 0 && -idx > count[part])
          throw Error(at + what[part] + " index " + std::to_string(idx) + " out of range (" +
                      std::to_string(count[part]) + " " + what[part] + "(s) before it)");
        if (e == c.size()) break;
      }
    }
  });
}

std::vector<std::string> obj_mtllibs(const std::string& text) {
  std::vector<std::string> out;
  each_line(text, [&](int, const std::string& line) {
    const std::vector<std::string> w = words(line);
    if (!w.empty() && w[0] == "mtllib")
      for (std::size_t i = 1; i < w.size(); ++i) out.push_back(w[i]);
  });
  return out;
}

void check_mtl_text(const std::string& text, const std::string& name) {
  bool any = false;
  each_line(text, [&](int, const std::string& line) {
    const std::vector<std::string> w = words(line);
    any = any || (!w.empty() && w[0] == "newmtl");
  });
  if (!any) throw Error(name + ": no material (newmtl) in it, expected an MTL file");
}

}  // namespace wc
