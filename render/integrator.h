// THE tile loop and the path tracer (docs/rendering.md "Integrator"): tiles over
// wc::parallel_for; per pixel and sample a deterministic Sampler(seed, x, y, i); unidirectional
// path tracing with next-event estimation and MIS (power heuristic), Russian roulette,
// render.max_depth; water as a smooth dielectric with Beer–Lambert absorption over the length
// inside; foam as a Lambertian foam_color layer chosen with the foam opacity. Primary-hit
// styles shade camera samples themselves (render/style.h). Each pixel's value is the mean of its
// own samples, accumulated in sample order: the film is identical for any thread count.
#pragma once
#include <cstdint>
#include <string>

#include "render/direct_light.h"
#include "render/film.h"
#include "render/style.h"

namespace wc {

// Everything one frame's render reads.
struct FrameView {
  const World& world;
  const LightSet& lights;
  const Camera& camera;
  const RenderSettings& settings;
  const Style& style;
  const DirectLight& direct;
  WaterOptics water;
  double fps = 25;
  int frame = 1;
};

struct RenderStats {
  double seconds = 0;
  std::uint64_t rays = 0;     // every ray traced (camera, bounce, shadow)
  std::uint64_t samples = 0;  // camera samples
  int tiles = 0;
  double mrays_per_second() const { return seconds > 0 ? rays / seconds * 1e-6 : 0; }
};

// Renders the frame into `film` (sized to the settings' resolution); draws a progress bar on a
// terminal titled `title` (empty: none). Runs the style's post-process.
RenderStats render_tiles(const FrameView& view, Film& film, const std::string& title);

// The radiance along one camera ray (path traced styles). `first` receives the first hit and
// its albedo (the AOVs). `camera_hit`: the camera ray's hit when already traced (the pixel's
// packet, World::intersect_packet), else nullptr.
struct FirstHit {
  SurfaceHit hit;
  Rgb albedo;
};
Rgb trace_path(const FrameView& view, Ray ray, Sampler& sampler, FirstHit& first,
               std::uint64_t& rays, const SurfaceHit* camera_hit = nullptr);

}  // namespace wc
