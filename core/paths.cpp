#include "core/paths.h"

#include <system_error>

#include "core/error.h"

namespace wc {

namespace fs = std::filesystem;

namespace {
fs::path normal(const fs::path& p) {
  std::error_code ec;
  fs::path q = fs::weakly_canonical(p, ec);
  if (ec) q = fs::absolute(p, ec);
  q = q.lexically_normal();
  if (!q.has_filename() && q.has_parent_path() && q != q.root_path()) q = q.parent_path();
  return q;
}
}  // namespace

bool path_inside(const fs::path& p, const fs::path& dir) {
  const fs::path a = normal(p), d = normal(dir);
  auto ai = a.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++ai) {
    if (di->empty()) continue;  // a trailing separator
    if (ai == a.end() || *ai != *di) return false;
  }
  return true;
}

void check_output_spares_input(const fs::path& output, const fs::path& input) {
  if (path_inside(input, output))
    throw Error(output.string() + ": is or contains the input " + input.string() +
                " (the output folder is replaced as a whole; choose another)");
}

}  // namespace wc
