#include "author/resume_key.h"

#include <system_error>

#include "core/resume_dir.h"

namespace wc {

namespace fs = std::filesystem;

Json author_resume_key(const Scene& scene, SurfaceFormat format) {
  Json inputs = Json::array();
  for (const fs::path& in : scene.inputs)
    if (in != scene.file) inputs.push_back(input_identity(in));
  // A scene parsed from JSON in memory (tests) has no file to hash.
  std::error_code ec;
  const Json content = fs::is_regular_file(scene.file, ec) ? Json(file_hash(scene.file)) : Json();
  return {{"scene", fs::absolute(scene.file).lexically_normal().string()},
          {"scene_content", content},
          {"inputs", inputs},
          {"surface_format", surface_format_name(format)},
          {"program", program_identity()}};
}

}  // namespace wc
