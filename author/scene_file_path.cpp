#include "author/scene_file_path.h"

#include <system_error>

#include "core/error.h"
#include "core/input_file.h"

namespace wc {

namespace fs = std::filesystem;

fs::path existing_scene_file(const JsonView& v, const fs::path& dir) {
  const fs::path p = dir / v.string();
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(p, ec))) v.fail("no such file " + p.string());
  try {
    check_input_file(p);  // a folder, a device, a pipe, a loop of links
  } catch (const Error& e) {
    v.fail(e.what());
  }
  return fs::absolute(p, ec).lexically_normal();
}

}  // namespace wc
