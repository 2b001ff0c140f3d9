// The frame's geometry in Embree (docs/rendering.md "Geometry"): every water surface
// (render/water_geometry.h: an Embree grid where its triangles form one, else its triangle mesh,
// the topology built once and the vertices updated each frame, two time steps over the shutter
// for motion blur from the authored per-vertex velocities); the ground/bed plane
// (environment.ground*); the `set` of static OBJ models baked into world space; the advected
// objects as instances of their OBJ models with per-frame transforms (two time steps). intersect()
// returns the interpolated SurfaceHit: smooth shading normals, (s, t), velocity and foam of the
// water from its wc::Mesh.
#pragma once
#include <map>
#include <memory>
#include <vector>

#include "author/objects.h"
#include "author/scene.h"
#include "core/obj_model.h"
#include "core/vecmath.h"
#include "render/device.h"
#include "render/hit.h"
#include "render/water_geometry.h"

namespace wc {

class Texture;
struct RenderSettings;
struct WaterCrossings;

// The Embree ray of r (tnear 0, every mask; id and flags 0), as World traces it
// (bench/render_bench replays the renderer's rays through bare Embree with it).
void to_embree(const Ray& r, RTCRay& e);

struct WorldOptions {
  bool refit = true;  // false: rebuild the water's BVH every frame (for the measurement)
  // A water surface whose triangles form a grid goes to Embree as a grid (render/water_grid.h);
  // false: always as its triangles (tests and benchmarks compare the two).
  bool grid = true;
};

class World {
 public:
  // Reads the set's and objects' OBJ models (errors "<scene>: set[i].model: <obj>: <what>").
  // `rest_min_z`: the lowest point of the water at rest (the bed lies ground_depth below it).
  World(const EmbreeDevice& device, const Scene& scene, const RenderSettings& settings,
        double rest_min_z, WorldOptions options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // The frame's surfaces (same count and topology every frame), the objects' poses on this
  // frame and on the frame before (equal on the first frame: no blur), then commits.
  void update(const std::vector<SurfaceFrame>& surfaces, const std::vector<ObjectPose>& poses,
              const std::vector<ObjectPose>& previous_poses);

  SurfaceHit intersect(const Ray& ray) const;
  // intersect() of n <= 16 camera rays at once (one coherent Embree packet; the same hits as
  // n intersect() calls): render/camera_packet.cpp.
  void intersect_packet(const Ray* rays, int n, SurfaceHit* hits) const;
  // Water surfaces Embree has as grids (render/water_grid.h), of water_surfaces().
  int grid_surfaces() const;
  int water_surfaces() const { return int(water_geoms_.size()); }
  // Water surface k of the frame (k < water_surfaces()).
  const WaterGeometry& water_geometry(int k) const { return *water_geoms_[std::size_t(k)]; }
  // The surface index of the water geometry with Embree id `geom` (WaterCrossing::geom), or -1.
  int water_surface_of(unsigned geom) const {
    return geom < records_.size() && records_[geom].kind == Rec::Water ? records_[geom].index : -1;
  }
  // The nearest hit's kind, distance, position and (water only) normals, nothing else: what a
  // shadow ray crossing the water needs (direct_light.cpp).
  SurfaceHit intersect_shape(const Ray& ray) const;
  // intersect() but the water's velocity (the motion AOV's and the velocity style's, read at
  // camera hits only): what a path's later vertices need.
  SurfaceHit intersect_shading(const Ray& ray) const;
  bool occluded(const Ray& ray) const;  // anything before ray.tmax
  // A shadow ray that passes the water (caustics "off", direct_light.cpp): false when an opaque
  // surface lies before ray.tmax, else true with every water crossing before it, nearest
  // first; one rtcOccluded1 through the water geometries' filter (render/shadow_filter.cpp).
  bool water_crossings(const Ray& ray, WaterCrossings& out) const;

  // Benchmarks (bench/render_bench.cpp): every ray intersect() and occluded() trace is
  // appended to `log` (nullptr: off), to replay the same rays through bare Embree. One thread.
  struct TracedRay {
    Ray ray;
    bool occlusion;              // occluded() (rtcOccluded1), else intersect() (rtcIntersect1)
    bool through_water = false;  // water_crossings(): rtcOccluded1 passing the water
  };
  void log_rays(std::vector<TracedRay>* log) const { log_ = log; }

  const Bsdf& water() const { return *water_; }  // the dielectric
  const Bsdf& foam() const { return *foam_; }    // foam_color, Lambertian
  float ground_z() const { return ground_z_; }
  float rest_z() const { return rest_z_; }  // the water's lowest point at rest
  bool has_ground() const { return ground_; }
  std::size_t triangle_count() const;
  double seconds_last_commit() const { return commit_seconds_; }

 private:
  struct Model;
  struct Instance;
  enum class Rec { Water, Ground, Set, Instance };
  struct Record {
    Rec kind;
    int index;
  };
  void add_ground(const Scene& scene);
  void add_set(const Scene& scene);
  void add_objects(const Scene& scene);
  // Attaches g to the top scene and records what its hits are (records_); its geometry id.
  unsigned attach(RTCGeometry g, Rec kind, int index);
  SurfaceHit intersect(const Ray& ray, HitDetail detail) const;
  SurfaceHit finish_hit(const Ray& ray, const RTCRayHit& rh, HitDetail detail) const;
  const Bsdf* own_material(std::unique_ptr<Bsdf> b);
  // One material per MTL material of m (make_material), its map_Kd `textures[i]`.
  std::vector<const Bsdf*> obj_materials(
      const ObjModel& m, const std::vector<std::shared_ptr<const Texture>>& textures);

  const EmbreeDevice& device_;
  EmbreeScene scene_;
  WorldOptions options_;
  double fps_ = 25, shutter_ = 0.5;
  bool ground_ = true;
  float ground_z_ = 0, rest_z_ = 0;
  std::vector<Record> records_;  // by geometry id of the top scene
  std::vector<std::unique_ptr<WaterGeometry>> water_geoms_;
  std::vector<std::unique_ptr<EmbreeGeometry>> static_geoms_;
  const Bsdf* ground_bsdf_ = nullptr;
  // The set: world-space triangles and each triangle's material.
  ObjModel set_mesh_;
  std::vector<const Bsdf*> set_materials_;
  std::map<std::string, std::unique_ptr<Model>> models_;
  std::vector<std::unique_ptr<Instance>> instances_;
  std::vector<std::unique_ptr<Bsdf>> bsdfs_;
  std::unique_ptr<Bsdf> water_, foam_;
  double commit_seconds_ = 0;
  mutable std::vector<TracedRay>* log_ = nullptr;
};

}  // namespace wc
