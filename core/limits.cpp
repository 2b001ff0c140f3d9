#include "core/limits.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace wc {

namespace {

double physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 16.0 * (1ull << 30);  // unknown: assume 16 GiB
  return double(pages) * double(page);
}

// WATERCAST_MEMORY_LIMIT: "17179869184", "16G", "512M", "1.5T"; < 0 when unset.
double env_limit() {
  const char* e = std::getenv("WATERCAST_MEMORY_LIMIT");
  if (!e || !*e) return -1;
  const std::string s = e;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  std::string unit(end);
  if (unit == "K" || unit == "k" || unit == "KiB")
    v *= 1024.0;
  else if (unit == "M" || unit == "m" || unit == "MiB")
    v *= 1024.0 * 1024;
  else if (unit == "G" || unit == "g" || unit == "GiB")
    v *= 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "t" || unit == "TiB")
    v *= 1024.0 * 1024 * 1024 * 1024;
  else if (!unit.empty())
    v = -1;
  if (end == s.c_str() || !std::isfinite(v) || v <= 0)
    throw Error("WATERCAST_MEMORY_LIMIT '" + s +
                "': expected a positive size in bytes, or with K, M, G or T (16G)");
  return v;
}

}  // namespace

double memory_limit() {
  static const double limit = [] {
    const double phys = 0.75 * physical_memory();
    const double env = env_limit();
    return env > 0 && env < phys ? env : phys;
  }();
  return limit;
}

std::string format_bytes(double bytes) {
  static const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) bytes /= 1024.0, ++u;
  char buf[64];
  if (u == 0)
    std::snprintf(buf, sizeof buf, "%.0f bytes", bytes);
  else
    std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}

std::string memory_shortfall(double bytes) {
  const double limit = memory_limit();
  if (bytes <= limit) return "";
  return "needs " + format_bytes(bytes) + " (limit " + format_bytes(limit) + ")";
}

void check_memory(const std::string& what, double bytes, int exit_code) {
  const std::string s = memory_shortfall(bytes);
  if (!s.empty()) throw Error(what + " " + s, exit_code);
}

}  // namespace wc
