// Objects in the water (thesis Section 4.4, eqs. 4.11–4.19; Section 4.6, eq. 4.20; the lake
// with reeds and the stream with rubber ducks of Section 4.7).
// Floating objects are advected through the surface's velocity field on its grid (advect.h),
// placed on the shaped surface by eq. 4.20 (so they ride its height) and tilted with its
// normal. Anchored objects (reeds) keep their root where they were placed, on the surface at
// rest, and bend with the local water velocity w (world units per second), see
// docs/authoring.md: the target tilt is max_bend · tanh(|w_h| / speed_ref) towards the
// horizontal part w_h of w, and the tilt follows it as a damped spring (natural frequency in
// Hz, damping ratio), integrated in seconds, so the motion is the same at any frame rate.
// Floating objects with `heading: flow` face a smoothed velocity (time constant in seconds)
// and turn at most max_turn_rate degrees a second. Given the written mesh, floating objects
// sit on it (surface_locator.h), not on the bilinear grid.
// Transforms: position of the model's origin and a unit quaternion [w, x, y, z] turning the
// model's axes (+z up, +x forward) into the world's (z up).
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "author/advect.h"
#include "author/shape.h"
#include "author/surface_locator.h"
#include "core/json_io.h"

namespace wc {

enum class ObjectKind { Floating, Anchored };
enum class Heading { Fixed, Flow };

struct ObjectSpec {
  std::string name;
  std::size_t surface = 0;  // the scene's surface it is on (Scene::surface_at)
  ObjectKind kind = ObjectKind::Floating;
  std::filesystem::path model;  // OBJ file (absolute)
  // Start (floating) or root (anchored): grid position in the surface's pixels, or a world
  // point (x, y, z) projected onto the surface at rest when `in_world`.
  Vec2d grid{0, 0};
  bool in_world = false;
  Vec3d world{0, 0, 0};
  double scale = 1.0;
  double yaw_deg = 0.0;  // about +z; with Heading::Flow added to the flow's direction
  Heading heading = Heading::Fixed;
  double offset = 0.0;  // floating: raise the origin along the normal (world units)
  // Floating, Heading::Flow: the velocity's time constant of exponential smoothing
  // (seconds; 0: none) and the largest turn (degrees a second).
  double heading_smoothing_s = 0.5;
  double max_turn_rate_deg = 90.0;
  // Anchored: stalk length (world units, before scale), the largest tilt, the speed at which
  // the tilt reaches tanh(1) ≈ 76% of it, and the tilt's damped spring: natural frequency
  // (Hz) and damping ratio (1: critical).
  double length = 1.0;
  double max_bend_deg = 45.0;
  double speed_ref = 0.5;
  double natural_frequency_hz = 1.0;
  double damping_ratio = 0.7;
  // Deprecated per-frame lag in (0, 1] (0: not given). When given it becomes a critically
  // damped spring with the same time constant at the scene's fps: tau = -1/(fps ln(1 - r)).
  double response = 0.0;
};

// The spring a deprecated per-frame `response` stands for at `fps` (natural frequency
// 1/(2π tau), damping ratio 1).
void spring_from_response(double response, double fps, double& natural_frequency_hz,
                          double& damping_ratio);

struct ObjectPose {
  Vec2d grid;      // position on the grid
  Vec3d position;  // world
  Quat rotation;
  Vec3d tip{0, 0, 0};   // anchored: the stalk's tip
  double bend_deg = 0;  // anchored: current tilt
};

// The objects of one surface over the frames.
class ObjectSimulator {
 public:
  // Resolves world start points against the surface at rest; throws Error naming
  // `what`[i] (e.g. "scene.json: objects[2].start_world") when one is off the surface, i the
  // object's number in `numbers` (the scene's objects on another surface are not in specs)
  // or, when numbers is empty, its index in specs.
  ObjectSimulator(std::vector<ObjectSpec> specs, const BaseGrid& base, const ShapeSettings& shape,
                  const std::string& what, const std::vector<std::size_t>& numbers = {});
  const std::vector<ObjectSpec>& specs() const { return specs_; }
  std::size_t size() const { return specs_.size(); }

  // Frame t's velocities (u, v on the grid; the global flow already in them) update the
  // reeds' bend (the spring advanced by one frame, 1/fps seconds) and the floating objects'
  // smoothed headings for frame t. Call once per frame, before poses() and advance().
  void update_bend(const Field& u, const Field& v);
  // Only the reeds' springs of update_bend (the floating objects untouched): a looping scene
  // passes its whole loop through them before its first frame (AuthoredFrames), so the sway
  // is periodic.
  void update_springs(const Field& u, const Field& v);
  bool has_anchored() const;
  // The reeds' tilt vectors (radians), to compare one pass's end with the last.
  const std::vector<Vec3d>& spring_state() const { return bend_; }
  // Poses on frame t's shaped surface: floating objects on the bilinear grid (eq. 4.20).
  std::vector<ObjectPose> poses(const ShapedGrid& g) const;
  // Poses on frame t's written mesh (SurfaceAuthor::mesh(): the subdivided surface): floating
  // objects at the point of the mesh's triangles at their grid position, tilted with its
  // interpolated normals. The mesh's (s, t) and triangles must stay those of the first call.
  std::vector<ObjectPose> poses(const ShapedGrid& g, const Mesh& written) const;
  bool has_floating() const;
  // Moves the floating objects from frame t to t+1 (eqs. 4.11–4.19).
  void advance(const Field& u, const Field& v);

 private:
  Vec3d world_velocity(const Field& u, const Field& v, Vec2d p) const;
  std::vector<ObjectPose> poses_on(const ShapedGrid& g, const Mesh* written) const;
  std::vector<ObjectSpec> specs_;
  const BaseGrid& base_;
  ShapeSettings shape_;
  GridMotion motion_;
  ShapedGrid rest_;          // the surface at rest (heights 0), for anchored roots
  std::vector<Vec2d> pos_;   // grid positions
  std::vector<Vec3d> bend_;  // anchored: current tilt vector (radians, horizontal)
  std::vector<Vec3d> bend_rate_, bend_target_;  // anchored: its rate (1/s), last target
  std::vector<Vec3d> flow_;                     // floating: smoothed world velocity
  std::vector<double> yaw_;                     // floating: flow heading (radians)
  bool first_bend_ = true;    // floating: the first heading update snaps to the flow
  bool first_spring_ = true;  // anchored: the first update starts at rest in the flow
  mutable std::unique_ptr<SurfaceLocator> locator_;
};

// Grid position of a world point on the placed base at rest (nearest sample, then
// Gauss–Newton on the bilinear surface); `ok` false when it is off the surface.
Vec2d grid_position_of(const ShapedGrid& rest, Vec3d world, bool& ok);

// Accumulates the poses per frame and writes DIR/objects.json (docs/scenes.md).
class ObjectTrack {
 public:
  explicit ObjectTrack(const std::vector<ObjectSpec>& specs)
      : specs_(specs), frames_(specs.size()) {}
  void add(int frame, const std::vector<ObjectPose>& poses);
  Json to_json(double fps, int first, int last) const;

 private:
  std::vector<ObjectSpec> specs_;
  std::vector<Json> frames_;  // per object: array of frame records
};

}  // namespace wc
