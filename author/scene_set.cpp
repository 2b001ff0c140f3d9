// The scene's `set` section (see scene_set.h).
#include "author/scene_set.h"

#include <stdlib.h>

#include <system_error>

#include "author/scene.h"
#include "author/scene_file_path.h"
#include "author/set_pieces.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/json_io.h"

namespace wc {

namespace {

namespace fs = std::filesystem;

Vec3d vec3(const JsonView& v, double lo, double hi) {
  if (v.size() != 3) v.fail("expected three numbers");
  return {v.at(std::size_t(0)).number(lo, hi), v.at(std::size_t(1)).number(lo, hi),
          v.at(std::size_t(2)).number(lo, hi)};
}

Vec3f rgb(const JsonView& v) {
  return Vec3f(vec3(v, 0, 1));
}

}  // namespace

std::vector<SetItem> read_scene_set(const Scene& scene) {
  std::vector<SetItem> out;
  if (scene.set.is_null()) return out;
  const JsonView set(scene.set, scene.file.string(), "set");
  for (std::size_t k = 0; k < set.size(); ++k) {
    const JsonView v = set.at(k);
    v.expect_object();
    if (v.has("type")) continue;  // a set piece (scene_set_items)
    v.allow_keys({"model", "material", "position", "rotation", "scale"});
    SetItem it;
    it.model = existing_scene_file(v.at("model"), scene.dir);
    if (v.has("position")) it.position = vec3(v.at("position"), -1e6, 1e6);
    if (v.has("rotation")) it.rotation_deg = vec3(v.at("rotation"), -360, 360);
    if (v.has("scale")) it.scale = v.at("scale").number(1e-6, 1e6);
    if (v.has("material")) {
      const JsonView m = v.at("material");
      m.expect_object();
      m.allow_keys({"color", "specular", "roughness", "texture"});
      SetMaterial sm;
      if (m.has("color")) sm.color = rgb(m.at("color"));
      if (m.has("specular")) sm.specular = rgb(m.at("specular"));
      if (m.has("roughness")) sm.roughness = float(m.at("roughness").number(0.01, 1));
      if (m.has("texture")) sm.texture = existing_scene_file(m.at("texture"), scene.dir);
      it.material = sm;
    }
    out.push_back(std::move(it));
  }
  return out;
}

std::vector<SetItem> scene_set_items(const Scene& scene) {
  std::vector<SetItem> out = read_scene_set(scene);
  if (!has_set_pieces(scene)) return out;
  const std::vector<SetPieceMesh> pieces = make_set_pieces(scene);
  std::string tmpl = (fs::temp_directory_path() / "watercast-set-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw Error(tmpl + ": cannot make a temporary folder");
  auto dir = std::shared_ptr<const fs::path>(new fs::path(tmpl), [](const fs::path* p) {
    std::error_code ec;
    fs::remove_all(*p, ec);
    delete p;
  });
  write_set_obj(pieces, *dir);
  SetItem it;
  it.model = *dir / "set.obj";
  it.generated = dir;
  out.push_back(std::move(it));
  return out;
}

}  // namespace wc
