// `watercast render --from DIR`: the frames a `watercast author` run wrote
// (../shared/docs/interfaces.md "Authored output"): DIR/author.json, surface.####.ply (binary
// little-endian, vertex properties x y z nx ny nz s t vx vy vz foam), foam.####.exr (channel
// foam) and objects.json; a scene with several surfaces has surface.NAME.####.ply and
// foam.NAME.####.exr for each, listed in author.json's "surfaces".
#pragma once
#include <filesystem>
#include <vector>

#include "author/compact_frames.h"
#include "author/objects.h"
#include "author/scene.h"
#include "core/field.h"
#include "core/json_io.h"
#include "core/mesh.h"

namespace wc {

class AuthoredInput {
 public:
  // Checks DIR/author.json (which must list the scene's surfaces) and reads objects.json
  // (which must list the scene's objects).
  AuthoredInput(std::filesystem::path dir, const Scene& scene);
  bool has_frame(int t) const { return t >= first_ && t <= last_; }
  void load(int t);  // frame t's meshes and foam maps
  std::size_t surface_count() const { return files_.size(); }
  const Mesh& mesh(std::size_t k = 0) const { return mesh_.at(k); }
  const Field& foam(std::size_t k = 0) const { return foam_.at(k); }
  std::vector<ObjectPose> poses(int t) const;

 private:
  std::filesystem::path dir_;
  int first_ = 1, last_ = 0;
  Json objects_;
  std::size_t object_count_ = 0;
  std::vector<std::pair<std::string, std::string>> files_;  // per surface: mesh, EXR patterns
  std::vector<AuthoredSurfaceReader> readers_;              // per surface: PLY or compact
  std::vector<Mesh> mesh_;
  std::vector<Field> foam_;
};

}  // namespace wc
