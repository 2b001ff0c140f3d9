// A scene file (docs/scenes.md): JSON naming water patches (paths relative to the scene
// file), the authoring operations that combine them into one surface (a tree of lazy
// PatchSources, author/operations.h), how the surface is shaped and placed, its foam layers,
// objects, the global flow, the frame range, and the camera, lights, environment, render and
// export settings (validated here and kept as plain data for render and export).
// Every error names the file and the field: "scenes/river.json: sources.river.overlap:
// expected a number"; unknown keys are errors.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "author/light_settings.h"
#include "author/objects.h"
#include "author/shape.h"
#include "core/frame_range.h"
#include "core/patch_source.h"

namespace wc {

// Memory estimates (core/limits.h) checked when a scene loads (a source's frame:
// author/source_parse.h, kSourceBytesPerPixel). A vertex of the subdivided surface: the mesh twice
// (built and being written: 12 floats a vertex, 2 triangles of 3 indices) and OpenSubdiv's refined
// topology and primvars; measured ~510 bytes (peak RSS of level 4 on a 100x100 patch, 2.5M
// vertices), with a margin.
inline constexpr double kSubdividedBytesPerVertex = 560;

struct FoamLayer {
  PatchSourcePtr source;  // its foam channel, sampled at the surface's (s,t)
  double opacity = 1.0;
};

struct SurfaceSettings {
  // In a scene with several surfaces (`surfaces`), its name (letters, digits, '_', '-'): the
  // files surface.NAME.####.ply and foam.NAME.####.exr, and objects' `surface`. Empty for the
  // one-surface shorthand `surface`.
  std::string name;
  std::string field = "surface";  // the scene's field, for messages ("surfaces[1]")
  PatchSourcePtr source;          // the surface's patch, global flow included
  BaseSpec base;
  ShapeSettings shape;  // height_scale, fps, placement
  int subdivision = 1;
  bool patch_foam = false;  // use the source's own foam channel (opt-in: foam.from_patch)
  std::vector<FoamLayer> foam_layers;
  int foam_width = 0, foam_height = 0;  // foam.####.exr size; 0: the grid's
};

struct CameraSettings {
  Vec3d position{0, -6, 4};
  Vec3d look_at{0, 0, 0};
  Vec3d up{0, 0, 1};
  double fov_deg = 45;        // vertical field of view
  double aperture = 0;        // lens radius (0: pinhole)
  double focus_distance = 0;  // 0: the look_at distance
};

struct EnvironmentSettings {
  Vec3d sky_zenith{0.25, 0.45, 0.85}, sky_horizon{0.75, 0.85, 0.95};
  std::filesystem::path hdri;  // optional equirectangular image (absolute)
  double hdri_strength = 1.0;
  double hdri_rotation_deg = 0.0;
  bool ground = true;
  Vec3d ground_color{0.35, 0.3, 0.22};
  double ground_depth = 1.0;  // the bed below the water surface (world units)
  double water_ior = 1.333;
  Vec3d water_color{0.02, 0.12, 0.14};       // deep-water tint
  Vec3d water_absorption{0.45, 0.09, 0.06};  // per world unit
  Vec3d foam_color{0.95, 0.95, 0.95};
};

struct ExportSettings {
  std::vector<std::string> targets;   // pov blender vdb exr
  double vdb_voxel_size = 0.05;       // world units
  double vdb_depth = 1.0;             // water column below the surface (world units)
  int exr_width = 0, exr_height = 0;  // height/velocity maps; 0: the grid's
  double vdb_max_voxels = 1e8;        // narrow-band voxels a frame may have (docs/export.md)
  std::string pov_surface = "mesh2";  // mesh2 | height_field (a rectangle's height field)
};

struct Scene {
  std::filesystem::path file;  // as given
  std::filesystem::path dir;   // the scene file's folder (relative paths start here)
  std::string name;
  double fps = 25;
  FrameRange frames;  // the scene's frames (1-based, of the surfaces' sources)
  // The frames are one period of a loop: every surface's source loops (author/scene_loops.h)
  // and has exactly the scene's frames, 1 to the last. The reeds' springs are then periodic
  // too (author/authored_frames.cpp).
  bool loops = false;
  std::map<std::string, PatchSourcePtr> sources;  // every named source
  // The water surfaces: `surface` is the first (the only one of a one-surface scene), and
  // other_surfaces the rest of the scene's `surfaces` list, in order.
  SurfaceSettings surface;
  std::vector<SurfaceSettings> other_surfaces;
  std::size_t surface_count() const { return 1 + other_surfaces.size(); }
  const SurfaceSettings& surface_at(std::size_t k) const {
    return k == 0 ? surface : other_surfaces.at(k - 1);
  }
  Vec2d global_flow{0, 0};  // pixels per frame, added to every surface's velocities
  std::vector<ObjectSpec> objects;
  CameraSettings camera;
  std::vector<LightSettings> lights;
  EnvironmentSettings environment;
  // The `render` and `set` sections as written (null when absent), read by
  // author/render_settings.h and author/scene_set.h for the renderer and the exporters.
  Json render;
  Json set;
  ExportSettings export_settings;
  std::vector<std::filesystem::path> inputs;  // every file and patch folder it reads
};

// Throws when writing (replacing) the output folder `out` would delete or overwrite one of
// the scene's inputs (a patch, the scene file, a model): "-o p/lake: is or contains...".
void check_output_spares_inputs(const Scene& scene, const std::filesystem::path& out);

// Reads and checks a scene file; opens (lazily) every patch it names. Errors: wc::Error
// naming "<file>: <field path>: <what>".
Scene load_scene(const std::filesystem::path& file);
// The same from parsed JSON (tests), `file` naming it in errors, paths relative to `dir`.
Scene parse_scene(const Json& j, const std::filesystem::path& file,
                  const std::filesystem::path& dir);

// The sources section (scene_sources.cpp): every named source built from `sources`, patches
// opened relative to dir. A source reference elsewhere is a name or an inline definition.
class SourceBuilder {
 public:
  // `sources` may be null (a scene with inline sources only).
  SourceBuilder(const JsonView* sources, std::filesystem::path dir);
  // A reference: "name" or an inline {"op": ...} object.
  PatchSourcePtr ref(const JsonView& v);
  PatchSourcePtr named(const std::string& name, const JsonView& where);
  const std::map<std::string, PatchSourcePtr>& all() const { return built_; }
  const std::vector<std::filesystem::path>& patch_dirs() const { return patch_dirs_; }
  void build_all();

 private:
  PatchSourcePtr build(const JsonView& def);       // build_op and a memory check
  PatchSourcePtr build_op(const JsonView& def);    // the operation itself
  PatchSourcePtr open(const JsonView& path_view);  // a patch folder, remembered
  std::vector<std::filesystem::path> patch_dirs_;
  std::unique_ptr<JsonView> sources_;
  std::filesystem::path dir_;
  std::map<std::string, PatchSourcePtr> built_;
  std::vector<std::string> building_;  // for cycles
};

}  // namespace wc
