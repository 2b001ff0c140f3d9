// The render module's public header (docs/rendering.md): render one frame of a scene into an
// in-memory film (tests, benchmarks, other verbs), or a range of frames into image files
// (`watercast render`).
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "author/render_settings.h"
#include "author/scene.h"
#include "core/frame_range.h"
#include "render/film.h"
#include "render/integrator.h"

namespace wc {

// Renders the frames of one scene, authoring each frame in process with SurfaceAuthor (the
// same code path as `author`: bit-identical meshes), or reading a folder `author` wrote.
// Frames must be asked in increasing order (objects are advected from the scene's first frame).
class FrameRenderer {
 public:
  // settings: read_render_settings(scene) with any overrides. from_dir: a folder written by
  // `watercast author` for this scene (empty: author in process). Throws wc::Error on bad
  // input (models, HDRI, style).
  FrameRenderer(const Scene& scene, const RenderSettings& settings,
                const std::filesystem::path& from_dir = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Authors (or reads) frame t and renders it into `film`; progress bar titled `title` on a
  // terminal (empty: none).
  RenderStats render(int t, Film& film, const std::string& title = "");
  const RenderSettings& settings() const;
  // A hash of everything the images depend on but the frame number (settings, the scene
  // file's bytes, its patches, models, HDRI, the program).
  const std::string& settings_hash() const;
  double last_frame_overhead_seconds() const;  // authoring + BVH update of the last frame
  double last_frame_world_seconds() const;     // of which the World's update (BVH build)
  bool display_referred() const;               // the style's (film.h OutputOptions)
  // The next-event strategy of render.caustics (render/direct_light.h; manifold_stats reads
  // the manifold solver's counts from it).
  const DirectLight& direct_light() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One rendered frame of render_scene, for the benchmark (bench/render_bench.cpp): when its
// authoring began and when its image was written (seconds since render_scene was called; the
// image is written while the next frame renders), how long its tiles rendered and how long
// authoring it and updating the World took (and of that the World's update alone).
struct FrameTiming {
  int frame = 0;
  double started_at = 0, written_at = 0, render_seconds = 0, update_seconds = 0, world_seconds = 0;
  std::uint64_t samples = 0, rays = 0;
};

struct RenderJob {
  std::string pattern;  // -o IMAGE_PATTERN (#### for the frame number)
  std::optional<FrameRange> frames;
  bool resume = false;
  std::filesystem::path from_dir;
  // Called (on the calling thread) after each rendered frame's image is written.
  std::function<void(const FrameTiming&)> on_frame;
};

struct RenderRunResult {
  FrameRange frames;
  int rendered = 0, skipped = 0;
  double seconds = 0, setup_seconds = 0;  // in all; the FrameRenderer's set-up
  std::vector<FrameTiming> timings;       // the rendered frames'
};

// Removes the hidden temporaries a killed run left beside `target` (AtomicFile's
// ".<stem>.tmp-*<ext>").
void remove_stale_temporaries(const std::filesystem::path& target);

// The lights' unoccluded downwelling radiance above the first surface's centre
// (direct_light.h downwelling_radiance: every light and the sky or HDRI), the A of the water's
// in-scatter (1 - exp(-a d)) water_color A; the exporters carry it (export/render_conventions.h).
Vec3d scene_water_ambient(const Scene& scene);

// `watercast render`: every frame of the job, each image written atomically; with resume,
// frames whose file exists with the same settings hash are skipped. Prints one line per frame
// on stdout unless quiet (wc::Progress::quiet()).
RenderRunResult render_scene(const Scene& scene, const RenderSettings& settings,
                             const RenderJob& job);
// Everything render_scene checks before any work (the range, the -o pattern: one run of #, a
// known extension; the resolution and its memory; every frame's folder and name length),
// also run by `watercast farm` before it writes a script. Returns the frames' paths.
std::vector<std::filesystem::path> check_render_job(const Scene& scene,
                                                    const RenderSettings& settings,
                                                    const RenderJob& job);
// The resolution against its limit and the film's memory against the machine's.
void check_render_size(const Scene& scene, const RenderSettings& settings);

}  // namespace wc
