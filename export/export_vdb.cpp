// `--to vdb` (docs/export.md "VDB"): water.####.vdb per frame with the grids `surface`
// (level set), `vel` (vec3s) and `foam` (vdb_module/vdb_water.h), written by the VDB module
// (vdb_module.h: OpenVDB is loaded on the first frame only); a scene with several surfaces has
// water.NAME.####.vdb for each (its own grids: a level set per surface, not their union).
// Scene keys: export.vdb_voxel_size (world units, 0.05), export.vdb_depth (the water column
// below the surface, 1), export.vdb_max_voxels (the most narrow-band voxels a frame may
// have, 1e8: a voxel size that would give more is refused before any work).
// The level set is made from the same Catmull-Clark limit surface as the written mesh, but
// refined only as far as the voxels need (level_for_voxel): meshToVolume's time goes with the
// triangle count, and triangles much smaller than a voxel add time, not detail.
#include <algorithm>
#include <cmath>
#include <memory>

#include "author/subdivide.h"
#include "author/surface_files.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/limits.h"
#include "export/exporter.h"
#include "export/vdb_module.h"
#include "export/water_body.h"

namespace wc {

namespace {

// Area and boundary length of the base at rest (local units).
void base_area(const BaseGrid& g, double& area, double& perimeter) {
  area = perimeter = 0;
  const int W = g.width, H = g.height, cols = g.wrap_x ? W : W - 1;
  for (int j = 0; j + 1 < H; ++j)
    for (int i = 0; i < cols; ++i) {
      const int i1 = (i + 1) % W;
      const Vec3d d1 = g.point[g.index(i1, j + 1)] - g.point[g.index(i, j)];
      const Vec3d d2 = g.point[g.index(i, j + 1)] - g.point[g.index(i1, j)];
      area += 0.5 * length(cross(d1, d2));
    }
  for (int i = 0; i < cols; ++i) {
    const int i1 = (i + 1) % W;
    perimeter += length(g.point[g.index(i1, 0)] - g.point[g.index(i, 0)]);
    perimeter += length(g.point[g.index(i1, H - 1)] - g.point[g.index(i, H - 1)]);
  }
  if (!g.wrap_x)
    for (int j = 0; j + 1 < H; ++j) {
      perimeter += length(g.point[g.index(0, j + 1)] - g.point[g.index(0, j)]);
      perimeter += length(g.point[g.index(W - 1, j + 1)] - g.point[g.index(W - 1, j)]);
    }
}

// The longest edge of the base's grid at rest (local units).
double longest_cage_edge(const BaseGrid& g) {
  double e = 0;
  const int W = g.width, H = g.height;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Vec3d p = g.point[g.index(i, j)];
      if (i + 1 < W || g.wrap_x) e = std::max(e, length(g.point[g.index((i + 1) % W, j)] - p));
      if (j + 1 < H) e = std::max(e, length(g.point[g.index(i, j + 1)] - p));
    }
  return e;
}

// The coarsest subdivision level (at most the scene's) whose edges, at most `edge` world units
// at level 0, are at most 1.5 voxels: the vertices of every level lie on the same limit
// surface, and between them a chord of length h departs from the surface by h² κ / 8, under a
// tenth of a voxel wherever the radius of curvature 1/κ is at least 3 voxels (finer ripples
// than that a narrow band of this voxel size does not hold anyway).
int level_for_voxel(double edge, double voxel, int scene_level) {
  int l = 0;
  while (l < scene_level && edge / double(1 << l) > 1.5 * voxel) ++l;
  return l;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

class VdbExporter : public Exporter {
 public:
  std::string name() const override { return "vdb"; }
  void check(const ExportContext& ctx) const override {
    const ExportSettings& e = ctx.scene.export_settings;
    const std::string where = ctx.scene.file.string() + ": export.vdb_voxel_size: ";
    if (!(e.vdb_voxel_size > 0)) throw Error(where + "must be positive");
    double area, perimeter;
    base_area(ctx.base, area, perimeter);
    const double s = ctx.scene.surface_at(ctx.surface).shape.placement.scale;
    const double n =
        estimated_band_voxels(area * s * s, perimeter * s, e.vdb_depth, e.vdb_voxel_size);
    if (n > e.vdb_max_voxels) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "%g gives about %.3g voxels a frame, more than export.vdb_max_voxels (%.3g)",
                    e.vdb_voxel_size, n, e.vdb_max_voxels);
      throw Error(where + buf);
    }
    // The level set, the closest-triangle index, vel and foam: about 28 bytes a voxel, twice
    // for the tree overhead.
    const std::string need = memory_shortfall(n * 56);
    if (!need.empty()) throw Error(where + std::to_string(e.vdb_voxel_size) + " " + need);
  }
  void begin(const ExportContext& ctx) override {
    const double edge =
        longest_cage_edge(ctx.base) * ctx.scene.surface_at(ctx.surface).shape.placement.scale;
    const int level =
        level_for_voxel(edge, ctx.scene.export_settings.vdb_voxel_size, ctx.sub.level());
    if (level < ctx.sub.level()) {
      coarse_ = std::make_unique<SurfaceSubdivider>(ctx.base, level);
      coarse_->prepare(coarse_mesh_);
    }
  }
  void configure(const ExportContext& ctx) override {
    pattern_ = surface_file_pattern(ctx.scene, ctx.surface, "water.####.vdb");
  }
  std::vector<std::string> frame_files(int t) const override {
    return {expand_frame_pattern(pattern_, t)};
  }
  void write_frame(const ExportContext& ctx, const FrameData& f) override {
    const ExportSettings& e = ctx.scene.export_settings;
    const Mesh* m = &f.mesh;
    if (coarse_) {
      coarse_->evaluate(f.shaped, coarse_mesh_);
      m = &coarse_mesh_;
    }
    const vdb::Module& vdb = vdb::module();
    const WaterBody body = make_water_body(*m, Vec3f(f.shaped.up), float(e.vdb_depth));
    AtomicFile out(ctx.dir / frame_files(f.t)[0]);
    const std::string failed = vdb.write_water_vdb(out.temp().string(), body, *m, e.vdb_voxel_size);
    if (!failed.empty()) throw Error(out.target().string() + ": cannot write (" + failed + ")");
    out.commit();
  }
  void finish(const ExportContext&) override {}
  std::string readme(const ExportContext& ctx) const override {
    if (ctx.surface != 0) return {};
    const ExportSettings& e = ctx.scene.export_settings;
    std::string files;
    for (std::size_t k = 0; k < ctx.scene.surface_count(); ++k)
      files += std::string(files.empty() ? "" : ", ") + "`" +
               surface_file_pattern(ctx.scene, k, "water.####.vdb") + "`";
    return "## OpenVDB (`--to vdb`)\n\n"
           "Per frame " +
           files + ": the closed water body (the surface, a floor " + num(e.vdb_depth) +
           " below it, walls along its edge) as grid `surface` (a level "
           "set, half-width 3 voxels), its velocity `vel` (vec3s, world units/s) and `foam` (a "
           "fog volume, 0..1); voxel size " +
           num(e.vdb_voxel_size) +
           ", world axes (+z up: Blender's; in Houdini rotate -90 degrees about x).\n\n"
           "    vdb_print -l " +
           expand_frame_pattern(surface_file_pattern(ctx.scene, 0, "water.####.vdb"),
                                ctx.span().first) +
           "       # the grids\n"
           "\nIn Blender: Add > Volume > Import OpenVDB, the first frame's file (it reads the "
           "numbered files as a sequence); in Houdini: a File SOP of `water.$F4.vdb`.\n";
  }

 private:
  std::unique_ptr<SurfaceSubdivider> coarse_;  // null when the scene's level is needed
  Mesh coarse_mesh_;
  std::string pattern_ = "water.####.vdb";
};

}  // namespace

ExporterPtr make_vdb_exporter() {
  return std::make_unique<VdbExporter>();
}

}  // namespace wc
