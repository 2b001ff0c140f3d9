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

namespace wc {

Json authoring_settings(const Scene& scene) {
  std::error_code ec;
  if (!fs::is_regular_file(scene.file, ec)) return Json();
  const Json j = read_json_file(scene.file);
  Json s = Json::object();
  for (const char* k :
       {"fps", "frames", "sources", "surface", "surfaces", "global_flow", "objects"})
    if (j.is_object() && j.contains(k)) s[k] = j.at(k);
  Json inputs = Json::array();
  for (const fs::path& in : scene.inputs)
    if (in != scene.file) inputs.push_back(fs::absolute(in, ec).lexically_normal().string());
  return {{"settings", s}, {"inputs", inputs}};
}

namespace {
std::string short_text(const Json& j) {
  if (j.is_null()) return "absent";
  std::string t = j.dump();
  return t.size() > 60 ? t.substr(0, 57) + "..." : t;
}

std::string difference(const Json& a, const Json& b, const std::string& path) {
  if (a == b) return "";
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string d = difference(it.value(), b.contains(it.key()) ? b.at(it.key()) : Json(),
                                       path.empty() ? it.key() : path + "." + it.key());
      if (!d.empty()) return d;
    }
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key()))
        return (path.empty() ? it.key() : path + "." + it.key()) + " (absent there, " +
               short_text(it.value()) + " here)";
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string d = difference(a[i], b[i], path + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
  }
  return (path.empty() ? "the settings" : path) + " (" + short_text(a) + " there, " +
         short_text(b) + " here)";
}
}  // namespace

std::string authoring_difference(const Json& there, const Json& here) {
  const Json a = there.is_object() && there.contains("settings") ? there.at("settings") : Json();
  const Json b = here.is_object() && here.contains("settings") ? here.at("settings") : Json();
  std::string d = difference(a, b, "");
  if (!d.empty()) return d;
  const Json ia = there.is_object() ? there.value("inputs", Json()) : Json();
  const Json ib = here.is_object() ? here.value("inputs", Json()) : Json();
  if (ia != ib) return "the inputs (" + short_text(ia) + " there, " + short_text(ib) + " here)";
  return "";
}

}  // namespace wc
