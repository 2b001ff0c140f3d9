// Reading a folder written by `watercast author` (see authored_input.h).
#include "render/authored_input.h"

#include "author/ply_writer.h"
#include "author/resume_key.h"
#include "core/error.h"
#include "core/exr_io.h"
#include "core/frame_range.h"

namespace wc {

namespace fs = std::filesystem;

AuthoredInput::AuthoredInput(fs::path dir, const Scene& scene) : dir_(std::move(dir)) {
  const Json info = read_json_file(dir_ / "author.json");
  const JsonView v(info, (dir_ / "author.json").string());
  if (v.at("format").string() != "watercast-authored")
    v.at("format").fail("expected \"watercast-authored\"");
  // Authored from this scene's water and objects (author/resume_key.h); a folder without the
  // record (an older author) is taken as it is.
  if (info.contains("authored_from") && !info.at("authored_from").is_null()) {
    const Json here = authoring_settings(scene);
    const std::string d =
        here.is_null() ? "" : authoring_difference(info.at("authored_from"), here);
    if (!d.empty())
      throw Error(dir_.string() + ": authored from " +
                  info.value("scene", std::string("another scene")) +
                  " with other settings than " + scene.file.string() + ": " + d +
                  "; author it again for this scene");
  }
  const JsonView fr = v.at("frames");
  if (fr.size() != 2) fr.fail("expected [first, last]");
  first_ = fr.at(std::size_t(0)).integer(1, 1 << 30);
  last_ = fr.at(std::size_t(1)).integer(first_, 1 << 30);
  // Every surface's file patterns ("surfaces"; a folder without it has the one surface).
  if (v.has("surfaces")) {
    const JsonView list = v.at("surfaces");
    for (std::size_t k = 0; k < list.size(); ++k)
      files_.emplace_back(list.at(k).at("surface").at("files").string(),
                          list.at(k).at("foam").at("files").string());
  } else {
    files_.emplace_back("surface.####.ply", "foam.####.exr");
  }
  const JsonView where = v.has("surfaces") ? v.at("surfaces") : v;
  if (files_.size() != scene.surface_count())
    where.fail("lists " + std::to_string(files_.size()) + " surfaces, the scene has " +
               std::to_string(scene.surface_count()));
  for (const auto& [ply, exr] : files_)
    if (!has_frame_pattern(ply) || !has_frame_pattern(exr) ||
        fs::path(ply).filename() != fs::path(ply) || fs::path(exr).filename() != fs::path(exr))
      where.fail("expected file patterns with #### inside the folder");
  // The PLY or compact form of each surface (author/compact_frames.h), by its stem: the
  // pattern before ".####".
  for (const auto& f : files_)
    readers_.emplace_back(dir_, f.first.substr(0, f.first.find(".####")));
  mesh_.resize(files_.size());
  foam_.resize(files_.size());
  objects_ = read_json_file(dir_ / "objects.json");
  const JsonView o(objects_, (dir_ / "objects.json").string());
  object_count_ = o.at("objects").size();
  if (object_count_ != scene.objects.size())
    o.at("objects").fail("lists " + std::to_string(object_count_) + " objects, the scene has " +
                         std::to_string(scene.objects.size()));
}

void AuthoredInput::load(int t) {
  if (!has_frame(t))
    throw Error(dir_.string() + ": has frames " + std::to_string(first_) + "-" +
                std::to_string(last_) + ", not " + std::to_string(t));
  for (std::size_t k = 0; k < files_.size(); ++k) {
    readers_[k].read(t, mesh_[k]);
    const fs::path fp = dir_ / expand_frame_pattern(files_[k].second, t);
    ExrImage img = read_exr(fp);
    auto it = img.channels.find("foam");
    if (it == img.channels.end()) throw Error(fp.string() + ": no channel foam");
    foam_[k] = std::move(it->second);
  }
}

std::vector<ObjectPose> AuthoredInput::poses(int t) const {
  std::vector<ObjectPose> out;
  const JsonView o(objects_, (dir_ / "objects.json").string());
  const JsonView objs = o.at("objects");
  for (std::size_t k = 0; k < object_count_; ++k) {
    const JsonView frames = objs.at(k).at("frames");
    const std::size_t i = std::size_t(t - first_);
    if (i >= frames.size()) frames.fail("has no frame " + std::to_string(t));
    const JsonView f = frames.at(i);
    ObjectPose p;
    const JsonView pos = f.at("position"), rot = f.at("rotation");
    if (pos.size() != 3 || rot.size() != 4)
      f.fail("expected position [x, y, z], rotation [w, x, y, z]");
    p.position = {pos.at(std::size_t(0)).number(), pos.at(std::size_t(1)).number(),
                  pos.at(std::size_t(2)).number()};
    p.rotation = {rot.at(std::size_t(0)).number(), rot.at(std::size_t(1)).number(),
                  rot.at(std::size_t(2)).number(), rot.at(std::size_t(3)).number()};
    out.push_back(p);
  }
  return out;
}

}  // namespace wc
