// The exporters of `watercast export` (docs/export.md): each target (pov, blender, vdb, exr)
// is one class behind this interface, in one file (export_<target>.cpp), listed in
// exporters.cpp. The frame loop (export_run.cpp) authors each frame once (SurfaceAuthor, in
// memory) and hands it to every requested exporter: no re-authoring per target, no PLY round
// trip. Calls, in order: check() for every exporter before any work (refuse settings that
// cannot work, e.g. a voxel size giving too many voxels), configure() (what frame_files()
// needs: it is asked before the folder exists, to merge with an existing export), begin()
// once, write_frame() for every frame of the range not already complete from an interrupted
// run (frame_files() says which files make a frame complete), finish() once (the scene files
// that name every frame the folder holds: ExportContext::present, which also has the frames
// kept from an existing export of the same scene, docs/export.md "Adding frames").
// Every file is written atomically (AtomicFile) into ExportContext::dir, the one output folder
// of every target (docs/export.md "Layout"): file names differ between targets, and the run
// checks that no two exporters name the same frame file. The run writes what is shared: the
// set pieces (set.obj, set.mtl, set_NAME.png, as `author` writes them), README.md (each
// exporter's section, readme()) and export.json.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "author/objects.h"
#include "author/scene.h"
#include "author/shape.h"
#include "author/subdivide.h"
#include "core/field.h"
#include "core/frame_range.h"
#include "core/mesh.h"

namespace wc {

// A scene with several surfaces gets one exporter per target and surface, each with its
// surface's context: per-frame files carry the surface's name (author/surface_files.h:
// water.NAME.####.vdb), and the exporter of surface 0 writes what the scene has once
// (objects, the scene file naming every surface's files).
struct ExportContext {
  const Scene& scene;
  const BaseGrid& base;          // the surface's base at rest (local, before placement)
  const SurfaceSubdivider& sub;  // topology of every frame's mesh (prepare() gives st, faces)
  FrameRange range;              // the frames exported
  std::filesystem::path dir;     // the output folder (every target's files)
  std::size_t surface = 0;       // which of the scene's surfaces (Scene::surface_at)
  // Every frame the folder holds once done (sorted): the range and the frames kept from an
  // existing export (their files are in dir by finish()); empty before begin().
  std::vector<int> present = {};
  // The scene's set pieces as `author` writes them (author/set_pieces.h), written by the run
  // into dir before begin(): "set.obj" (its MTL and textures beside it); empty without pieces.
  std::string set_obj = {};
  // Its first to last frame (the range while present is empty).
  FrameRange span() const {
    return present.empty() ? range : FrameRange{present.front(), present.back()};
  }
};

// One authored frame, in memory.
struct FrameData {
  int t = 0;                             // frame number
  const Mesh& mesh;                      // the subdivided surface (world units, z up)
  const ShapedGrid& shaped;              // the grid before subdivision (world positions)
  const Field& height;                   // the patch's height on the grid (patch units)
  const Field& foam;                     // composited foam on the grid
  const Field& foam_map;                 // foam at the scene's foam resolution
  const std::vector<ObjectPose>& poses;  // one per scene object
};

class Exporter {
 public:
  virtual ~Exporter() = default;
  virtual std::string name() const = 0;
  // Before any work: throws Error naming the scene field when the settings cannot be
  // exported (the folder is not created yet).
  virtual void check(const ExportContext&) const {}
  // Sets what frame_files() needs (file names); writes nothing (ctx.dir may not exist yet).
  virtual void configure(const ExportContext&) {}
  virtual void begin(const ExportContext& ctx) = 0;
  // The files (names inside ctx.dir) that frame t consists of; a resumed run skips a frame
  // whose files all exist.
  virtual std::vector<std::string> frame_files(int t) const = 0;
  virtual void write_frame(const ExportContext& ctx, const FrameData& f) = 0;
  // Every frame of the range, written or kept from an interrupted run: the objects' poses
  // (for exporters that gather them into one file).
  virtual void note_poses(int /*t*/, const std::vector<ObjectPose>& /*poses*/) {}
  virtual void finish(const ExportContext& ctx) = 0;
  // After finish(): this target's section of the folder's README.md (markdown, from a "## "
  // heading: its files and the commands that use them); the exporter of surface 0 gives it.
  virtual std::string readme(const ExportContext& /*ctx*/) const { return {}; }
};

using ExporterPtr = std::unique_ptr<Exporter>;

// The table (exporters.cpp): "pov", "blender", "vdb", "exr".
const std::vector<std::string>& exporter_names();
// Throws UsageError("--to: unknown target 'x' (pov, blender, vdb, exr)") for another name.
ExporterPtr make_exporter(const std::string& name);

// One per target file (export_*.cpp).
ExporterPtr make_exr_exporter();
ExporterPtr make_vdb_exporter();
ExporterPtr make_pov_exporter();
ExporterPtr make_blender_exporter();

}  // namespace wc
