// `--to exr` (docs/export.md "EXR"): per frame, the authored surface's data maps in its (s,t)
// space at export.exr_resolution (default: the surface's grid):
//   maps.####.exr          layered, for compositing packages: `height` (float, world units
//                          along the base normal), `vel.u vel.v vel.w` (float, world units/s
//                          along world x, y, z), `foam` (half, 0..1)
//   displacement.####.exr  the height alone, one float channel `Y` (Blender's displacement
//                          modifier, a game engine's height map)
//   velocity.####.exr      velocity as float `R G B` = world x, y, z (units/s)
//   maps_foam.####.png     the maps' foam as 8-bit grey (a preview; the folder is shared with
//                          the other targets, whose foam.####.png is Blender's)
// Scene keys: export.exr_resolution [w, h].
#include <cmath>
#include <vector>

#include "author/surface_files.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/exr_io.h"
#include "core/field.h"
#include "core/limits.h"
#include "export/exporter.h"
#include "export/png_out.h"
#include "export/st_maps.h"

namespace wc {

namespace {

class ExrExporter : public Exporter {
 public:
  std::string name() const override { return "exr"; }
  // The maps of one frame in memory (height, three velocities, foam: floats), the EXR
  // writer's copy of each and the foam PNG: about 44 bytes a texel, refused before any work
  // when over the memory limit (core/limits.h), naming the key.
  void check(const ExportContext& ctx) const override {
    const ExportSettings& e = ctx.scene.export_settings;
    const double w = e.exr_width ? e.exr_width : ctx.base.width;
    const double h = e.exr_height ? e.exr_height : ctx.base.height;
    const std::string need = memory_shortfall(w * h * 44.0);
    if (!need.empty())
      throw Error(ctx.scene.file.string() +
                  ": export.exr_resolution: " + size_text(int(w), int(h)) + " maps " + need);
  }
  void configure(const ExportContext& ctx) override {
    const ExportSettings& e = ctx.scene.export_settings;
    w_ = e.exr_width ? e.exr_width : ctx.base.width;
    h_ = e.exr_height ? e.exr_height : ctx.base.height;
    scene_ = &ctx.scene, surface_ = ctx.surface;
  }
  void begin(const ExportContext&) override {}
  // Several surfaces: maps.NAME.####.exr and so on, per surface.
  std::vector<std::string> frame_files(int t) const override {
    std::vector<std::string> out;
    for (const char* p :
         {"maps.####.exr", "displacement.####.exr", "velocity.####.exr", "maps_foam.####.png"})
      out.push_back(expand_frame_pattern(surface_file_pattern(*scene_, surface_, p), t));
    return out;
  }
  void write_frame(const ExportContext& ctx, const FrameData& f) override {
    const StMaps m = make_st_maps(f, ctx.scene.surface_at(ctx.surface), ctx.base.wrap_x, w_, h_);
    const std::vector<std::string> names = frame_files(f.t);
    write(ctx.dir / names[0], {{"height", &m.height, ChannelType::Float},
                               {"vel.u", &m.vel_x, ChannelType::Float},
                               {"vel.v", &m.vel_y, ChannelType::Float},
                               {"vel.w", &m.vel_z, ChannelType::Float},
                               {"foam", &m.foam, ChannelType::Half}});
    write(ctx.dir / names[1], {{"Y", &m.height, ChannelType::Float}});
    write(ctx.dir / names[2], {{"R", &m.vel_x, ChannelType::Float},
                               {"G", &m.vel_y, ChannelType::Float},
                               {"B", &m.vel_z, ChannelType::Float}});
    write_grey_png(ctx.dir / names[3], m.foam);
  }
  void finish(const ExportContext&) override {}
  std::string readme(const ExportContext& ctx) const override {
    if (ctx.surface != 0) return {};
    const Scene& sc = ctx.scene;
    std::string s =
        "## EXR maps (`--to exr`)\n\nPer frame and surface, in the surface's (s,t) "
        "space (pixel (i, j) at s = i/(w-1), t = 1 - j/(h-1)), " +
        std::to_string(w_) + "x" + std::to_string(h_) + " for the first:\n";
    for (std::size_t k = 0; k < sc.surface_count(); ++k) {
      auto f = [&](const char* p) {  // appended piece by piece (GCC 12 -Wrestrict false positive)
        std::string r = "`";
        r += surface_file_pattern(sc, k, p);
        r += "`";
        return r;
      };
      s += "- " + (sc.surface_count() > 1 ? sc.surface_at(k).name + ": " : std::string()) +
           f("maps.####.exr") +
           " (float `height`, world units along the base normal; float `vel.u vel.v vel.w`, "
           "world velocity x y z in units/s; half `foam`, 0..1), " +
           f("displacement.####.exr") + " (float `Y`: the height alone), " +
           f("velocity.####.exr") + " (float `R G B` = velocity x y z), " +
           f("maps_foam.####.png") + " (the foam, 8-bit grey)\n";
    }
    const std::string first =
        expand_frame_pattern(surface_file_pattern(sc, 0, "maps.####.exr"), ctx.span().first);
    s += "\n    oiiotool --info -v " + first +
         "     # the channels\n"
         "    oiiotool " +
         first +
         " --ch height -o height.exr\n\n"
         "In Blender, a displacement modifier or shader reads `displacement.####.exr` (Non-Color, "
         "an image sequence) over the water's (s,t) UVs; a game engine reads it as a height map.\n";
    return s;
  }

 private:
  static void write(const fs::path& path, const std::vector<ExrChannelOut>& ch) {
    AtomicFile out(path);
    write_exr(out.temp(), ch, ExrCompression::Zip);
    out.commit();
  }
  int w_ = 0, h_ = 0;
  const Scene* scene_ = nullptr;
  std::size_t surface_ = 0;
};

}  // namespace

ExporterPtr make_exr_exporter() {
  return std::make_unique<ExrExporter>();
}

}  // namespace wc
