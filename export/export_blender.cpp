// `--to blender` (docs/export.md "Blender"): a folder that `blender -b --python load.py`
// turns into the scene (and `-- --save scene.blend` saves):
//   load.py            the script (export/load.py, embedded by blender_load_py.cpp)
//   watercast_look.py  the materials, world, lighting and render settings load.py makes
//   README.md          its section (readme(); the run writes the file): the commands
//                      that render it
//   blender.json       fps, frame range, counts, camera, lights, environment, render
//                      settings, objects with their per-frame transforms, and `surfaces`: per
//                      water surface its Blender object's name, file names and counts
//   topology.bin       the water mesh's triangles (int32 ×3 a face) then its (s,t) per
//                      vertex (float32 ×2), little endian: the same every frame
//   water.####.bin     the frame's vertex positions (float32 ×3, world units) then
//                      velocities (float32 ×3, world units per second), little endian
//   water.pc2          the positions of every frame as one PC2 point cache, written by
//                      finish() from the water.####.bin files (point_cache_pc2.h): load.py's
//                      Mesh Cache modifier deforms the water from it
//   foam.####.png      the foam opacity in (s,t) space, 8-bit grey (an image sequence in the
//                      water's material)
//   footprint.png      where the water column is, seen from above (footprint_mask.h): 8-bit
//                      grey over the world x-y bounds blender.json gives; the volume's density
// A scene with several surfaces has these per surface under author/surface_files.h's rule
// (topology.NAME.bin, water.NAME.####.bin, water.NAME.pc2, foam.NAME.####.png,
// footprint.NAME.png), each surface
// its own exporter (exporter.h); that of surface 0 writes blender.json and load.py, which
// build one water object per surface, named after it (one surface: "Water", as before).
#include <bit>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>

#include "author/render_settings.h"
#include "author/scene_set.h"
#include "author/surface_files.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/text_file.h"
#include "export/blender_load_py.h"
#include "export/exporter.h"
#include "export/footprint_mask.h"
#include "export/png_out.h"
#include "export/point_cache_pc2.h"
#include "export/render_conventions.h"

namespace wc {

namespace {

static_assert(std::endian::native == std::endian::little, "the .bin files are little endian");

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

// Writes the byte ranges in order to `path`, atomically.
void write_bin(const fs::path& path,
               std::initializer_list<std::pair<const void*, std::size_t>> parts) {
  AtomicFile out(path);
  {
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(out.temp().c_str(), "wb"));
    bool ok = bool(f);
    for (const auto& [p, n] : parts) ok = ok && std::fwrite(p, 1, n, f.get()) == n;
    if (!ok || std::fflush(f.get()) != 0) throw Error(path.string() + ": cannot write");
  }
  out.commit();
}

Json vec(const Vec3d& v) {
  return Json::array({v.x, v.y, v.z});
}

// Surface k's file names (author/surface_files.h: one surface keeps the plain names).
struct SurfaceFiles {
  std::string object;     // its Blender object: "Water", or the surface's name
  std::string topology;   // topology.bin / topology.NAME.bin
  std::string positions;  // water.####.bin / water.NAME.####.bin
  std::string cache;      // water.pc2 / water.NAME.pc2
  std::string foam;       // foam.####.png / foam.NAME.####.png
  std::string footprint;  // footprint.png / footprint.NAME.png (footprint_mask.h)
};

SurfaceFiles surface_files(const Scene& sc, std::size_t k) {
  return {sc.surface_count() == 1 ? "Water" : sc.surface_at(k).name,
          surface_file_stem(sc, k, "topology") + ".bin",
          surface_file_pattern(sc, k, "water.####.bin"),
          surface_file_stem(sc, k, "water") + ".pc2",
          surface_file_pattern(sc, k, "foam.####.png"),
          surface_file_stem(sc, k, "footprint") + ".png"};
}

std::uintmax_t file_bytes(const fs::path& p) {
  std::error_code ec;
  const std::uintmax_t n = fs::file_size(p, ec);
  if (ec) throw Error(p.string() + ": cannot read (" + ec.message() + ")");
  return n;
}

// Surface k's vertex and triangle counts, from the files its exporter wrote (the exporter of
// surface 0 writes blender.json but holds only its own surface's topology): the first
// frame's water.NAME.####.bin is 24 bytes a vertex, topology.NAME.bin 12 a triangle and 8 a
// vertex.
std::pair<std::uintmax_t, std::uintmax_t> written_counts(const fs::path& dir, const SurfaceFiles& f,
                                                         int first) {
  const fs::path frame = dir / expand_frame_pattern(f.positions, first);
  const std::uintmax_t fb = file_bytes(frame), tb = file_bytes(dir / f.topology);
  const std::uintmax_t n = fb / 24;
  if (n == 0 || fb % 24 != 0 || tb < 8 * n || (tb - 8 * n) % 12 != 0)
    throw Error(frame.string() + ": " + std::to_string(fb) + " bytes do not match " + f.topology +
                "'s " + std::to_string(tb));
  return {n, (tb - 8 * n) / 12};
}

// blender.json's `surfaces`: per surface of the scene its object's name, file names and
// counts (surface 0's from ctx, the others' from their files); `vertices` and `triangles`
// get the sums.
Json surfaces_json(const ExportContext& ctx, std::uintmax_t& vertices, std::uintmax_t& triangles) {
  Json out = Json::array();
  for (std::size_t k = 0; k < ctx.scene.surface_count(); ++k) {
    const SurfaceFiles f = surface_files(ctx.scene, k);
    const auto [n, tri] = k == 0 ? std::pair<std::uintmax_t, std::uintmax_t>(
                                       ctx.sub.vertex_count(), ctx.sub.triangle_count())
                                 : written_counts(ctx.dir, f, ctx.range.first);
    vertices += n, triangles += tri;
    const FootprintMask fm = footprint_bounds(ctx.scene, k);
    out.push_back({{"object", f.object},
                   {"footprint",
                    {{"image", f.footprint},
                     {"min", Json::array({fm.x0, fm.y0})},
                     {"max", Json::array({fm.x1, fm.y1})}}},
                   {"topology", f.topology},
                   {"positions", f.positions},
                   {"cache", f.cache},
                   {"foam", f.foam},
                   {"vertices", n},
                   {"triangles", tri}});
  }
  return out;
}

// Its section of the folder's README.md: its files and the commands that render them.
std::string readme_section(const ExportContext& ctx) {
  const Scene& sc = ctx.scene;
  const FrameRange span = ctx.span();
  const std::string frames = std::to_string(span.first) + "-" + std::to_string(span.last);
  std::string s =
      std::string("## Blender, Cycles (`--to blender`)\n\n") +
      "Build the scene in Blender 3.4 or later and render it:\n\n" +
      "    blender -b --python load.py -- --output render.####.exr   # every frame, linear EXR\n" +
      "    blender -b --python load.py -- --frames " + frames +
      " --resolution 480x270 --samples 64 --output render.####.png\n" +
      "    blender -b --python load.py -- --render-frame " + std::to_string(span.first) +
      " --output still.png\n" +
      "    blender -b --python load.py -- --save scene.blend          # then open it (allow its "
      "script)\n" +
      "    blender -b --python load.py -- --help\n\n" +
      "Files: `load.py` (the script), `watercast_look.py` (the materials, world and render\n" +
      "settings it makes), `blender.json` (camera, lights, environment, render\n" +
      "settings, objects and their per-frame poses, the surfaces' file names); per water surface\n";
  for (std::size_t k = 0; k < sc.surface_count(); ++k) {
    const SurfaceFiles f = surface_files(sc, k);
    s += "- object `" + f.object + "`: `" + f.topology + "` (triangles, (s,t)), `" + f.positions +
         "` (positions, velocities), `" + f.cache + "` (the point cache of every frame), `" +
         f.foam + "` (foam opacity), `" + f.footprint +
         "` (where its water column is, seen from above: the volume's density)\n";
  }
  if (!ctx.set_obj.empty())
    s += "- the set: `set.obj` imported with its `set.mtl` images as Lambertian materials "
         "(objects `Set" +
         std::to_string(read_scene_set(sc).size()) + "` and its children)\n";
  s += "\nMaterials, lights and render settings follow watercast's renderer; what Cycles cannot\n"
       "carry is listed in watercast's docs/export.md (\"Blender\").\n";
  return s;
}

class BlenderExporter : public Exporter {
 public:
  std::string name() const override { return "blender"; }
  void configure(const ExportContext& ctx) override {
    files_ = surface_files(ctx.scene, ctx.surface);
  }
  void begin(const ExportContext& ctx) override {
    Mesh m;
    ctx.sub.prepare(m);
    static_assert(sizeof(std::array<int, 3>) == 12 && sizeof(Vec2f) == 8);
    write_bin(ctx.dir / files_.topology,
              {{m.triangles.data(), m.triangles.size() * 12}, {m.st.data(), m.st.size() * 8}});
    const FootprintMask fm = footprint_mask(ctx.scene, ctx.surface);
    write_png(ctx.dir / files_.footprint, fm.width, fm.height, 1, 8, fm.pixels.data());
    // The objects' poses reach the exporter of surface 0 (export_run.cpp), which writes them.
    poses_.assign(ctx.surface == 0 ? ctx.scene.objects.size() : 0, Json::array());
  }
  std::vector<std::string> frame_files(int t) const override {
    return {expand_frame_pattern(files_.positions, t), expand_frame_pattern(files_.foam, t)};
  }
  void write_frame(const ExportContext& ctx, const FrameData& f) override {
    static_assert(sizeof(Vec3f) == 12);
    const std::size_t n = f.mesh.vertex_count() * 12;
    write_bin(ctx.dir / frame_files(f.t)[0],
              {{f.mesh.position.data(), n}, {f.mesh.velocity.data(), n}});
    write_grey_png(ctx.dir / frame_files(f.t)[1], f.foam_map);
  }
  void note_poses(int t, const std::vector<ObjectPose>& poses) override {
    for (std::size_t i = 0; i < poses.size() && i < poses_.size(); ++i) {
      const Quat& q = poses[i].rotation;
      poses_[i].push_back({{"frame", t},
                           {"position", vec(poses[i].position)},
                           {"rotation", Json::array({q.w, q.x, q.y, q.z})}});
    }
  }
  void finish(const ExportContext& ctx) override {
    // Every surface: its point cache, from its complete per-frame files (atomically: a
    // killed export leaves none, --resume rebuilds it).
    write_pc2_from_frames(ctx.dir / files_.cache, cache_frames(ctx), int(ctx.sub.vertex_count()),
                          float(ctx.span().first));
    // blender.json and load.py, once: by the exporter of surface 0.
    if (ctx.surface != 0) return;
    const Scene& sc = ctx.scene;
    const CameraSettings& c = sc.camera;
    const EnvironmentSettings& e = sc.environment;
    const RenderSettings rs = read_render_settings(sc);
    std::uintmax_t vertices = 0, triangles = 0;
    const Json surfaces = surfaces_json(ctx, vertices, triangles);
    Json lights = Json::array();
    for (const LightSettings& l : sc.lights)
      lights.push_back({{"type", l.type},
                        {"direction", vec(l.direction)},
                        {"position", vec(l.position)},
                        {"color", vec(l.color)},
                        {"intensity", l.intensity},
                        {"angle", l.angle_deg}});
    Json objects = Json::array();
    for (std::size_t i = 0; i < sc.objects.size(); ++i)
      objects.push_back({{"name", sc.objects[i].name},
                         {"model", sc.objects[i].model.string()},
                         {"scale", sc.objects[i].scale},
                         {"frames", poses_[i]}});
    Json set = Json::array();
    for (const SetItem& it : read_scene_set(sc)) {
      Json item = {{"model", it.model.string()},
                   {"position", vec(it.position)},
                   {"rotation", vec(it.rotation_deg)},
                   {"scale", it.scale}};
      // The set item's own material (else load.py uses the OBJ's MTL Kd / map_Kd).
      if (it.material)
        item["material"] = {{"color", vec(Vec3d(it.material->color))},
                            {"texture", it.material->texture.string()}};
      set.push_back(item);
    }
    // The set pieces: the run's set.obj in this folder (a path relative to it), with its MTL
    // materials (set.mtl's map_Kd images), at the identity placement: world units, +z up.
    if (!ctx.set_obj.empty())
      set.push_back({{"model", ctx.set_obj},
                     {"pieces", true},
                     {"position", vec(Vec3d{0, 0, 0})},
                     {"rotation", vec(Vec3d{0, 0, 0})},
                     {"scale", 1.0}});
    const double focus = c.focus_distance > 0 ? c.focus_distance : length(c.look_at - c.position);
    const Json j = {{"format", "watercast-blender"},
                    {"version", 2},
                    {"name", sc.name},
                    {"fps", sc.fps},
                    {"frames", Json::array({ctx.span().first, ctx.span().last})},
                    {"vertices", vertices},
                    {"triangles", triangles},
                    {"surfaces", surfaces},
                    {"camera",
                     {{"position", vec(c.position)},
                      {"look_at", vec(c.look_at)},
                      {"up", vec(c.up)},
                      {"fov", c.fov_deg},
                      {"aperture", c.aperture},
                      {"focus_distance", focus}}},
                    {"lights", lights},
                    {"environment",
                     {{"sky_zenith", vec(e.sky_zenith)},
                      {"sky_horizon", vec(e.sky_horizon)},
                      {"ground", e.ground},
                      {"ground_color", vec(e.ground_color)},
                      {"ground_z", ground_height(sc)},
                      {"hdri", e.hdri.empty() ? Json() : Json(e.hdri.string())},
                      {"hdri_strength", e.hdri_strength},
                      {"hdri_rotation", e.hdri_rotation_deg},
                      {"water_ambient", vec(water_ambient(sc))},
                      {"water_ior", e.water_ior},
                      {"water_color", vec(e.water_color)},
                      {"water_absorption", vec(e.water_absorption)},
                      {"foam_color", vec(e.foam_color)}}},
                    {"render",
                     {{"resolution", Json::array({rs.width, rs.height})},
                      {"spp", rs.spp},
                      {"max_depth", rs.max_depth},
                      {"seed", rs.seed},
                      {"caustics", caustics_name(rs.caustics)},
                      {"filter", filter_name(rs.filter)},
                      {"filter_radius", rs.filter_radius},
                      {"transparent_background", rs.transparent_background},
                      {"shutter", rs.shutter},
                      {"exposure", rs.exposure},
                      {"view_transform", view_transform_name(rs.view_transform)}}},
                    {"objects", objects},
                    {"set", set}};
    write_json_file(ctx.dir / "blender.json", j);
    write_text_file(ctx.dir / "load.py", kBlenderLoadPy);
    write_text_file(ctx.dir / "watercast_look.py", kBlenderLookPy);
  }
  std::string readme(const ExportContext& ctx) const override {
    return ctx.surface == 0 ? readme_section(ctx) : std::string();
  }

 private:
  // The per-frame files this surface's point cache is built from, one a sample, in order:
  // every frame the folder holds (ctx.present: this run's and those kept from an existing
  // export); a frame missing between two holds the one before it (docs/export.md "Adding
  // frames").
  std::vector<fs::path> cache_frames(const ExportContext& ctx) const {
    std::vector<fs::path> frames;
    for (std::size_t i = 0; i < ctx.present.size(); ++i) {
      const int upto = i + 1 < ctx.present.size() ? ctx.present[i + 1] : ctx.present[i] + 1;
      for (int t = ctx.present[i]; t < upto; ++t)
        frames.push_back(ctx.dir / frame_files(ctx.present[i])[0]);
    }
    return frames;
  }

  SurfaceFiles files_;
  std::vector<Json> poses_;
};

}  // namespace

ExporterPtr make_blender_exporter() {
  return std::make_unique<BlenderExporter>();
}

}  // namespace wc
