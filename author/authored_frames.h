// The per-frame authoring loop, once, for `author`, `render` and `export` (docs/authoring.md
// "The frame loop"): frame by frame, in increasing order, every surface of the scene loaded
// from its source frame, its foam composited, shaped and subdivided (SurfaceAuthor), and the
// objects posed on the surface they float on, then advanced to the next frame. The objects'
// state is sequential (advection, the reeds' springs, smoothed headings): it starts at the
// scene's first frame, so visiting a later frame first passes through the frames before it
// (each read and its objects advanced, nothing else built). Callers decide per frame and per
// surface how much they need (a frame whose files a resumed run already has only places the
// objects). One frame per surface is held at a time. In a scene whose frames are one period
// of a loop (Scene::loops), the reeds' springs first pass through the whole loop (until a
// pass changes no tilt by more than 1e-5 rad, at most three passes), so frame 1 follows the
// loop's last frame and their sway repeats with the water.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "author/objects.h"
#include "author/scene.h"
#include "author/surface_author.h"

namespace wc {

// How much of a surface a visited frame needs.
enum class FrameUse {
  Poses,    // only what posing its objects needs (the shaped grid, the mesh under floating
            // objects); nothing at all on a surface without objects
  Surface,  // the whole frame: shaped, subdivided (mesh(), foam(), foam_map()) and posed
};

class AuthoredFrames {
 public:
  // The scene must outlive it. Errors in objects' start points name the scene's fields.
  explicit AuthoredFrames(const Scene& scene);
  ~AuthoredFrames();

  std::size_t surface_count() const { return surfaces_.size(); }
  SurfaceAuthor& surface(std::size_t k) { return *surfaces_[k].author; }
  const SurfaceAuthor& surface(std::size_t k) const { return *surfaces_[k].author; }
  bool has_objects() const { return object_count_ > 0; }

  // Visits frame t (in the scene's frames, after the frame visited last), every surface with
  // `use`, or surface k with uses[k].
  void visit(int t, FrameUse use);
  void visit(int t, const std::vector<FrameUse>& uses);
  int frame() const { return visited_; }  // the frame visited last (0: none yet)
  // Frame t's object poses, in the scene's order (empty without objects).
  const std::vector<ObjectPose>& poses() const { return poses_; }

 private:
  struct Surface {
    std::unique_ptr<SurfaceAuthor> author;
    std::unique_ptr<ObjectSimulator> sim;  // its objects
    std::vector<std::size_t> objects;      // their indices in scene.objects
  };
  void pass_through(int t);  // frame t's objects advanced, nothing built
  void warm_springs();       // a looping scene's reeds through the loop before its first frame
  bool warmed_ = false;
  const Scene& scene_;
  std::vector<Surface> surfaces_;
  std::size_t object_count_ = 0;
  int next_ = 0;     // the first frame not visited or passed through yet
  int visited_ = 0;  // the frame visited last
  std::vector<ObjectPose> poses_;
};

}  // namespace wc
