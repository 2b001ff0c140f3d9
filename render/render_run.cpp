// The render frame loop (see render.h): in-process authoring (AuthoredFrames, as `author`
// does) or a folder `author` wrote, the frame's World update, the tile loop, atomic images.
#include <cmath>
#include <cstdio>
#include <system_error>
#include <vector>

#include "author/authored_frames.h"
#include "author/objects.h"
#include "author/scene_set.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field.h"
#include "core/frame_range.h"
#include "core/limits.h"
#include "core/media.h"
#include "core/output_lock.h"
#include "core/patch_source.h"
#include "core/progress.h"
#include "core/resume_dir.h"
#include "render/authored_input.h"
#include "render/camera.h"
#include "render/device.h"
#include "render/direct_light.h"
#include "render/geometry.h"
#include "render/lights.h"
#include "render/manifold_light.h"
#include "render/render.h"
#include "render/style.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

// Caustics "manifold": one line a frame on what the solver did (the counts since `b`).
// `what`: "" for the refraction connections, " reflection" for the reflection ones.
void print_manifold_stats(int t, const ManifoldStats& a, const ManifoldStats& b,
                          const char* what = "") {
  const double c = double(a.connections - b.connections), n = double(a.solves - b.solves);
  if (!(c > 0) || !(n > 0)) return;
  std::printf(
      "frame %d: manifold%s %.0f connections, %.2f solutions each, %.2f Newton steps a solve, "
      "%.1f%% of solves converged, %.2f Bernoulli trials a connection (%llu cut); %.1f%% of "
      "first seeds converged\n",
      t, what, c, double(a.solutions - b.solutions) / c, double(a.iterations - b.iterations) / n,
      100.0 * double(a.converged - b.converged) / n, double(a.trials - b.trials) / c,
      static_cast<unsigned long long>(a.capped - b.capped),
      100.0 * double(a.first_converged - b.first_converged) /
          double(std::max<std::uint64_t>(1, a.first - b.first)));
}

// The lowest point of surface k's water at rest (its placed base), where the bed's depth
// counts from (the minimum over every surface).
double rest_min_z(const Scene& scene, std::size_t k, const BaseGrid& base) {
  const Placement& pl = scene.surface_at(k).shape.placement;
  const Mat3 R = pl.rotation();
  double z = INFINITY;
  for (std::size_t i = 0; i < base.point.size(); ++i)
    z = std::min(z, pl.position.z + (R * (base.point[i] * pl.scale)).z);
  return z;
}

std::string hash_settings(const Scene& scene, const RenderSettings& rs, const fs::path& from) {
  Json patches = Json::object();
  for (const auto& [name, src] : scene.sources)
    if (const auto* disk = dynamic_cast<const DiskPatchSource*>(src.get()))
      patches[name] = text_hash(patch_info_to_json(disk->info()).dump());
  Json files = Json::array();
  std::error_code ec;
  auto add = [&](const fs::path& f) {
    if (!f.empty() && fs::is_regular_file(f, ec)) files.push_back(file_hash(f));
  };
  add(scene.file);
  for (const ObjectSpec& o : scene.objects) add(o.model);
  for (const SetItem& s : read_scene_set(scene)) {
    add(s.model);
    if (s.material) add(s.material->texture);
  }
  add(scene.environment.hdri);
  Json key = {{"render", render_settings_json(rs)},
              {"files", files},
              {"patches", patches},
              {"program", program_identity()}};
  if (!from.empty()) key["from"] = file_hash(from / "author.json");
  return text_hash(key.dump());
}

}  // namespace

struct FrameRenderer::Impl {
  const Scene& scene;
  RenderSettings rs;
  fs::path from;
  EmbreeDevice device;
  // Per surface: its base closes round (a disc or ring map, SurfaceFrame::closed_around). The
  // base grids themselves are the authors' (or, with --from, made once and dropped).
  std::vector<bool> wrap;
  std::unique_ptr<AuthoredFrames> author;  // in-process authoring
  std::unique_ptr<AuthoredInput> input;    // --from DIR
  std::unique_ptr<World> world;
  std::unique_ptr<LightSet> lights;
  std::unique_ptr<Camera> camera;
  std::unique_ptr<Style> style;
  std::unique_ptr<DirectLight> direct;
  WaterOptics water;
  int next = 1;
  std::vector<ObjectPose> poses, previous;
  std::vector<Field> foam;              // per surface: a resampled foam map's storage
  std::vector<const Field*> foam_maps;  // per surface: this frame's (in foam or the source's)
  std::string hash;
  double overhead = 0;

  Impl(const Scene& s, const RenderSettings& settings, const fs::path& from_dir)
      : scene(s), rs(settings), from(from_dir) {
    check_render_size(s, rs);
    style = make_style(rs.style);
    if (from.empty()) author = std::make_unique<AuthoredFrames>(s);
    double z = INFINITY;
    for (std::size_t k = 0; k < s.surface_count(); ++k) {
      if (author) {
        const BaseGrid& b = author->surface(k).base();
        const double r = rest_min_z(s, k, b);
        water.rest_level.push_back(float(r));  // each body's rest level (render/water_edge.h)
        z = std::min(z, r);
        wrap.push_back(b.wrap_x);
      } else {
        const SurfaceSettings& ss = s.surface_at(k);
        const BaseGrid b = make_base_grid(ss.base, ss.source->width(), ss.source->height(),
                                          s.file.string() + ": " + ss.field + ".base");
        const double r = rest_min_z(s, k, b);
        water.rest_level.push_back(float(r));  // each body's rest level (render/water_edge.h)
        z = std::min(z, r);
        wrap.push_back(b.wrap_x);
      }
    }
    if (!std::isfinite(z)) z = s.surface.shape.placement.position.z;
    if (!from.empty()) input = std::make_unique<AuthoredInput>(from, s);
    foam.resize(wrap.size());
    foam_maps.assign(wrap.size(), nullptr);
    world = std::make_unique<World>(device, s, rs, z);
    lights = std::make_unique<LightSet>(s);
    camera = std::make_unique<Camera>(s.camera, rs.width, rs.height);
    const EnvironmentSettings& e = s.environment;
    water.sigma_a = Rgb(e.water_absorption);
    water.deep_colour = Rgb(e.water_color);
    water.ior = float(e.water_ior);
    water.ambient =
        downwelling_radiance(*lights, Vec3f(s.surface.shape.placement.position) + Vec3f(0, 0, 1));
    direct = make_direct_light(rs.caustics, *world, *lights, water);
    next = s.frames.first;
    hash = hash_settings(s, rs, from);
  }

  // Authors frame t, and the objects' poses on frame t - 1 for motion blur (AuthoredFrames
  // passes through the frames before; objects advect from the scene's first frame).
  void author_to(int t) {
    if (t < next) throw Error("internal: FrameRenderer frames must increase");
    if (author->has_objects() && t - 1 >= next) {
      author->visit(t - 1, FrameUse::Poses);
      poses = author->poses();
    }
    previous = std::move(poses);
    author->visit(t, FrameUse::Surface);
    poses = author->poses();
    next = t + 1;
    if (previous.size() != poses.size() || t == scene.frames.first) previous = poses;
    for (std::size_t k = 0; k < foam.size(); ++k)
      foam_maps[k] = &author->surface(k).foam_map(foam[k]);
  }
};

FrameRenderer::FrameRenderer(const Scene& scene, const RenderSettings& settings,
                             const fs::path& from_dir)
    : impl_(std::make_unique<Impl>(scene, settings, from_dir)) {}

FrameRenderer::~FrameRenderer() = default;

const RenderSettings& FrameRenderer::settings() const {
  return impl_->rs;
}
const std::string& FrameRenderer::settings_hash() const {
  return impl_->hash;
}
double FrameRenderer::last_frame_overhead_seconds() const {
  return impl_->overhead;
}
double FrameRenderer::last_frame_world_seconds() const {
  return impl_->world->seconds_last_commit();
}
bool FrameRenderer::display_referred() const {
  return impl_->style->display_referred();
}
const DirectLight& FrameRenderer::direct_light() const {
  return *impl_->direct;
}

RenderStats FrameRenderer::render(int t, Film& film, const std::string& title) {
  Impl& m = *impl_;
  if (!m.scene.frames.contains(t))
    throw Error("frame " + std::to_string(t) + " is outside the scene's frames");
  const Stopwatch sw;
  std::vector<SurfaceFrame> sf(m.wrap.size());  // every surface: its mesh and foam
  for (std::size_t k = 0; k < sf.size(); ++k) {
    sf[k].closed_around = m.wrap[k];
  }
  if (m.author) {
    m.author_to(t);
    for (std::size_t k = 0; k < sf.size(); ++k) {
      sf[k].mesh = &m.author->surface(k).mesh();
      sf[k].foam_map = m.foam_maps[k];
    }
  } else {
    m.input->load(t);
    for (std::size_t k = 0; k < sf.size(); ++k) {
      sf[k].mesh = &m.input->mesh(k);
      sf[k].foam_map = &m.input->foam(k);
    }
    m.poses = m.input->poses(t);
    m.previous =
        t > m.scene.frames.first && m.input->has_frame(t - 1) ? m.input->poses(t - 1) : m.poses;
  }
  m.world->update(sf, m.poses, m.previous);
  m.overhead = sw.seconds();
  const FrameView view{*m.world,  *m.lights, *m.camera,   m.rs, *m.style,
                       *m.direct, m.water,   m.scene.fps, t};
  return render_tiles(view, film, title);
}

std::vector<fs::path> check_render_job(const Scene& scene, const RenderSettings& rs,
                                       const RenderJob& job) {
  check_scene_style(scene);  // the scene's own, even when --style overrides it
  const FrameRange range = job.frames.value_or(scene.frames);
  if (range.first < scene.frames.first || range.last > scene.frames.last)
    throw UsageError("--frames: " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                     " is outside the scene's frames " + std::to_string(scene.frames.first) + "-" +
                     std::to_string(scene.frames.last));
  if (job.pattern.empty()) throw UsageError("-o: expected an image path");
  check_frame_pattern(job.pattern, "-o");
  if (!has_frame_pattern(job.pattern) && range.count() > 1)
    throw UsageError("-o " + job.pattern + ": several frames need #### in the name");
  if (!film_extension_ok(job.pattern))
    throw UsageError("-o " + job.pattern + ": unknown image type (.exr, .png, .tif, .jpg)");
  check_render_size(scene, rs);
  std::vector<fs::path> targets;
  for (int t = range.first; t <= range.last; ++t) {
    targets.push_back(expand_frame_pattern(job.pattern, t));
    check_writable_parent(targets.back());  // also: its name and its temporary's fit
  }
  return targets;
}

void check_render_size(const Scene& scene, const RenderSettings& rs) {
  check_resolution(rs.width, rs.height, scene.file.string() + ": render.resolution", false);
  // The film (beauty, normal, albedo, motion, alpha, Z, foam: 56 bytes a pixel), its
  // per-tile accumulators and the written image's buffer: about 128 bytes a pixel, refused
  // before any work when over the memory limit (core/limits.h). The samples per pixel add
  // time, not memory (they are accumulated).
  const std::string need = memory_shortfall(double(rs.width) * rs.height * 128.0);
  if (!need.empty())
    throw Error(scene.file.string() + ": render.resolution: a " + size_text(rs.width, rs.height) +
                " film " + need);
}

RenderRunResult render_scene(const Scene& scene, const RenderSettings& settings,
                             const RenderJob& job) {
  const Stopwatch total;
  const FrameRange range = job.frames.value_or(scene.frames);
  const std::vector<fs::path> targets = check_render_job(scene, settings, job);
  // Every frame of the range is this run's until it ends (core/output_lock.h): a second
  // render of the same frames is refused now; a farm's tasks write disjoint frames.
  const OutputLocks locks(targets);
  for (const fs::path& target : targets) remove_stale_temporaries(target);  // ours to remove
  // 8-bit images are written through OpenImageIO in the media module (core/media.h): opened
  // before the first frame renders, so a missing module is said at once, not after a frame's
  // work. EXRs go through OpenEXR (render/film_exr.cpp): the module stays unloaded (its
  // libraries' pages, ~125 MB resident, docs/rendering.md "Memory").
  if (!film_is_exr(job.pattern)) media::module(("to write " + job.pattern).c_str());
  FrameRenderer fr(scene, settings, job.from_dir);
  const RenderSettings& rs = fr.settings();
  RenderRunResult r;
  r.frames = range;
  r.setup_seconds = total.seconds();
  std::vector<int> kept;            // for the --resume line (core/frame_range.h)
  ManifoldStats before;             // caustics "manifold": the solver's counts before this frame
  ManifoldStats before_reflection;  // of its reflection connections
  for (int t = range.first; t <= range.last; ++t) {
    const fs::path target = expand_frame_pattern(job.pattern, t);
    if (job.resume && read_settings_hash(target) == fr.settings_hash()) {
      ++r.skipped;
      kept.push_back(t);
      if (!Progress::quiet()) std::printf("frame %d: complete (%s), skipped\n", t, target.c_str());
      continue;
    }
    FrameTiming ft;
    ft.frame = t;
    ft.started_at = total.seconds();
    Film film;
    const RenderStats st = fr.render(t, film, "frame " + std::to_string(t));
    film.metadata["watercast:settings"] = fr.settings_hash();
    film.metadata["watercast:frame"] = std::to_string(t);
    film.metadata["Software"] = "watercast render";
    OutputOptions out;
    out.exposure = rs.exposure;
    out.view = rs.view_transform;
    out.exr_half = rs.exr_half;
    out.display_referred = fr.display_referred();
    out.dither_seed = rs.seed * 1000003ull + std::uint64_t(t);
    ft.render_seconds = st.seconds;
    ft.update_seconds = fr.last_frame_overhead_seconds();
    ft.world_seconds = fr.last_frame_world_seconds();
    ft.samples = st.samples;
    ft.rays = st.rays;
    // Written before the next frame starts: with the write overlapping frame t + 1 (a
    // second thread, tried), a task cancelled (farm) or killed while frame t + 1 rendered
    // could still finish frame t + 1 in the moment between the signals, and
    // tests/cli/farm_cli.sh's cancel-inside-a-frame check failed 1 time in 5
    // (docs/rendering.md "Per-frame overhead").
    write_film(film, target, out);
    ft.written_at = total.seconds();
    r.timings.push_back(ft);
    if (!Progress::quiet())
      std::printf("frame %d: %.2f s, %d spp, %.2f Mrays/s, %s\n", t,
                  st.seconds + fr.last_frame_overhead_seconds(), rs.spp, st.mrays_per_second(),
                  target.c_str());
    if (!Progress::quiet() && rs.adaptive_threshold > 0)  // render.adaptive's spend
      std::printf("frame %d: adaptive %g: %.1f spp a pixel on average (%.1f%% of %d)\n", t,
                  rs.adaptive_threshold, double(st.samples) / (double(rs.width) * rs.height),
                  100.0 * double(st.samples) / (double(rs.width) * rs.height * rs.spp), rs.spp);
    if (!Progress::quiet() && rs.caustics == Caustics::Manifold) {
      // The solver's work on this frame (render/manifold_light.h ManifoldStats).
      const ManifoldStats now = manifold_stats(fr.direct_light());
      print_manifold_stats(t, now, before);
      before = now;
      const ManifoldStats now_r = manifold_reflection_stats(fr.direct_light());
      print_manifold_stats(t, now_r, before_reflection, " reflection");
      before_reflection = now_r;
    }
    std::fflush(stdout);
    if (job.on_frame) job.on_frame(ft);
    ++r.rendered;
  }
  if (job.resume && !Progress::quiet())
    std::printf("%s\n", resume_summary(range, kept, "rendered").c_str());
  r.seconds = total.seconds();
  return r;
}

}  // namespace wc

namespace wc {

void remove_stale_temporaries(const fs::path& target) {
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  const std::string prefix = temp_prefix(target);
  const std::string ext = target.extension().string();
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.rfind(prefix, 0) == 0 && n.size() >= ext.size() &&
        n.compare(n.size() - ext.size(), ext.size(), ext) == 0)
      stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

Vec3d scene_water_ambient(const Scene& scene) {
  const LightSet lights(scene);
  const Rgb a =
      downwelling_radiance(lights, Vec3f(scene.surface.shape.placement.position) + Vec3f(0, 0, 1));
  return {a.x, a.y, a.z};
}

}  // namespace wc
