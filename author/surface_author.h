// One surface of a scene authored frame by frame in memory (docs/authoring.md): the source's
// frame, its foam layers composited, shaped onto the base and refined by OpenSubdiv. The one
// per-frame loop (author/authored_frames.h) holds one per surface for author, render and export.
#pragma once
#include <memory>

#include "author/scene.h"
#include "author/subdivide.h"
#include "core/mesh.h"

namespace wc {

// One surface, frame by frame, in memory (also for render and export). The base grid and the
// subdivision topology are built once; load() and build() re-evaluate everything that moves.
// The scene (and the surface, one of the scene's) must outlive it.
class SurfaceAuthor {
 public:
  explicit SurfaceAuthor(const Scene& scene) : SurfaceAuthor(scene, scene.surface) {}
  SurfaceAuthor(const Scene& scene, const SurfaceSettings& surface);
  const SurfaceSettings& settings() const { return surface_; }
  const BaseGrid& base() const { return base_; }
  const SurfaceSubdivider& subdivider() const { return *sub_; }

  // Reads frame t of the surface's source (1-based, in the source's frames).
  const PatchFrame& load(int t);
  // After load(t): composite the foam, shape, and (unless subdivide is false: a frame whose
  // files a resumed run already has, whose shaped grid only places the objects) subdivide.
  void build(bool subdivide = true);
  const PatchFrame& patch() const { return *frame_; }
  const Field& foam() const { return foam_; }  // on the grid, rows from the top (t = 1)
  const ShapedGrid& shaped() const { return shaped_; }
  const Mesh& mesh() const { return mesh_; }
  // Exchanges the mesh with `other`, which must be prepared for this surface
  // (subdivider().prepare), so a writer can hold one frame while the next is built.
  void swap_mesh(Mesh& other);
  // The foam opacity at the scene's foam resolution (docs/authoring.md: pixel (i, j) is at
  // s = i/(w-1) (i/w on a disc or ring), t = 1 - j/(h-1)).
  Field foam_map() const;
  // The same without a copy: foam() itself where the resolutions agree, else `storage`
  // (resized when needed) filled with the resampled map.
  const Field& foam_map(Field& storage) const;

 private:
  const SurfaceSettings& surface_;
  BaseGrid base_;
  std::unique_ptr<SurfaceSubdivider> sub_;
  PatchFrame scratch_, layer_scratch_;
  const PatchFrame* frame_ = nullptr;
  int t_ = 0;
  Field foam_;
  ShapedGrid shaped_;
  Mesh mesh_;
};

}  // namespace wc
