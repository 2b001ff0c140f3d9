// `watercast render --from DIR`: the frames a `watercast author` run wrote (docs/interfaces.md
// "Authored output"): DIR/author.json, surface.####.ply (binary little-endian, vertex
// properties x y z nx ny nz s t vx vy vz foam), foam.####.exr (channel foam) and objects.json.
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
  // Checks DIR/author.json and reads objects.json (which must list the scene's objects).
  AuthoredInput(std::filesystem::path dir, const Scene& scene);
  bool has_frame(int t) const { return t >= first_ && t <= last_; }
  void load(int t);  // frame t's mesh and foam map
  const Mesh& mesh() const { return mesh_; }
  const Field& foam() const { return foam_; }
  std::vector<ObjectPose> poses(int t) const;

 private:
  std::filesystem::path dir_;
  AuthoredSurfaceReader surface_;  // PLY or compact (author/compact_frames.h)
  int first_ = 1, last_ = 0;
  Json objects_;
  std::size_t object_count_ = 0;
  Mesh mesh_;
  Field foam_;
};

}  // namespace wc
