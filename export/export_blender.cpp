// `--to blender` (docs/export.md "Blender"): a folder that `blender -b --python load.py`
// turns into the scene (and `-- --save scene.blend` saves):
//   load.py            the script (blender_load_py.cpp)
//   blender.json       fps, frame range, counts, camera, lights, environment, render
//                      settings, objects with their per-frame transforms
//   topology.bin       the water mesh's triangles (int32 ×3 a face) then its (s,t) per
//                      vertex (float32 ×2), little endian: the same every frame
//   water.####.bin     the frame's vertex positions (float32 ×3, world units) then
//                      velocities (float32 ×3, world units per second), little endian
//   water.pc2          the positions of every frame as one PC2 point cache, written by
//                      finish() from the water.####.bin files (point_cache_pc2.h): load.py's
//                      Mesh Cache modifier deforms the water from it
//   foam.####.png      the foam opacity in (s,t) space, 8-bit grey (an image sequence in the
//                      water's material)
#include <bit>
#include <cstdio>
#include <fstream>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "export/blender_load_py.h"
#include "export/exporter.h"
#include "export/png_out.h"
#include "export/point_cache_pc2.h"
#include "render/render_settings.h"
#include "render/scene_set.h"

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

class BlenderExporter : public Exporter {
 public:
  std::string name() const override { return "blender"; }
  void begin(const ExportContext& ctx) override {
    Mesh m;
    ctx.sub.prepare(m);
    static_assert(sizeof(std::array<int, 3>) == 12 && sizeof(Vec2f) == 8);
    write_bin(ctx.dir / "topology.bin",
              {{m.triangles.data(), m.triangles.size() * 12}, {m.st.data(), m.st.size() * 8}});
    poses_.assign(ctx.scene.objects.size(), Json::array());
  }
  std::vector<std::string> frame_files(int t) const override {
    return {expand_frame_pattern("water.####.bin", t), expand_frame_pattern("foam.####.png", t)};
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
    const Scene& sc = ctx.scene;
    const CameraSettings& c = sc.camera;
    const EnvironmentSettings& e = sc.environment;
    const RenderSettings rs = read_render_settings(sc);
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
    for (const SetItem& it : read_scene_set(sc))
      set.push_back(
          {{"model", it.model.string()},
           {"position", vec(it.position)},
           {"rotation", vec(it.rotation_deg)},
           {"scale", it.scale},
           {"color", vec(it.material ? Vec3d(it.material->color) : Vec3d{0.8, 0.8, 0.8})}});
    const double focus = c.focus_distance > 0 ? c.focus_distance : length(c.look_at - c.position);
    const Json j = {{"format", "watercast-blender"},
                    {"version", 1},
                    {"name", sc.name},
                    {"fps", sc.fps},
                    {"frames", Json::array({ctx.span().first, ctx.span().last})},
                    {"vertices", ctx.sub.vertex_count()},
                    {"triangles", ctx.sub.triangle_count()},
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
                      {"ground_z", sc.surface.shape.placement.position.z - e.ground_depth},
                      {"water_ior", e.water_ior},
                      {"water_color", vec(e.water_color)},
                      {"water_absorption", vec(e.water_absorption)},
                      {"foam_color", vec(e.foam_color)}}},
                    {"render",
                     {{"resolution", Json::array({rs.width, rs.height})},
                      {"spp", rs.spp},
                      {"shutter", rs.shutter},
                      {"exposure", rs.exposure},
                      {"view_transform", view_transform_name(rs.view_transform)}}},
                    {"objects", objects},
                    {"set", set}};
    // Every frame the folder holds (ctx.present: this run's and those kept from an existing
    // export); a frame missing between two holds the one before it (docs/export.md "Adding
    // frames").
    std::vector<fs::path> frames;
    for (std::size_t i = 0; i < ctx.present.size(); ++i) {
      const int upto = i + 1 < ctx.present.size() ? ctx.present[i + 1] : ctx.present[i] + 1;
      for (int t = ctx.present[i]; t < upto; ++t)
        frames.push_back(ctx.dir / frame_files(ctx.present[i])[0]);
    }
    write_pc2_from_frames(ctx.dir / "water.pc2", frames, int(ctx.sub.vertex_count()),
                          float(ctx.span().first));
    write_json_file(ctx.dir / "blender.json", j);
    AtomicFile py(ctx.dir / "load.py");
    {
      std::ofstream f(py.temp(), std::ios::binary);
      f << kBlenderLoadPy;
      if (!f.good()) throw Error(py.target().string() + ": cannot write");
    }
    py.commit();
  }

 private:
  std::vector<Json> poses_;
};

}  // namespace

ExporterPtr make_blender_exporter() {
  return std::make_unique<BlenderExporter>();
}

}  // namespace wc
