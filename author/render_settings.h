// The scene's `render` section (docs/rendering.md "Scene keys"): the Scene keeps it as JSON
// (wc::Scene::render), this reads it for the renderer and the exporters. Errors name the file
// and the field: "scenes/a.json: render.spp: expected an integer from 1 to 1048576". The style's
// name is kept as written: which styles exist is the renderer's table (render/style.h,
// check_scene_style), so export does not depend on the renderer to read the section.
#pragma once
#include <cstdint>
#include <string>

#include "core/json_io.h"

namespace wc {

struct Scene;

enum class Caustics { Off, Path, Manifold };
enum class ViewTransform { Standard, Filmic };
enum class PixelFilter { Box, Gaussian, BlackmanHarris };

inline constexpr int kMaxResolution = 16384;  // per side
inline constexpr double kMaxPixels = 64.0 * 1024 * 1024;

// render.sampler: the style's own choice (photoreal: sobol; the others: independent), or one
// for every style (render/sampler.h).
enum class SamplerChoice { Style, Independent, Sobol };

struct RenderSettings {
  int width = 960, height = 540;
  int spp = 16;
  std::string style = "photoreal";
  int max_depth = 8;
  int rr_depth = 3;  // Russian roulette from this bounce on
  std::uint64_t seed = 0;
  double exposure = 0.0;  // stops
  double shutter = 0.5;   // fraction of a frame, centred on the frame's time
  Caustics caustics = Caustics::Manifold;  // the photoreal default (docs/rendering.md "Caustics")
  bool exr_half = false;
  ViewTransform view_transform = ViewTransform::Standard;
  PixelFilter filter = PixelFilter::BlackmanHarris;
  double filter_radius = 1.5;  // pixels (box: 0.5)
  int tile = 16;               // tile side in pixels
  // Escaped camera rays get alpha 0 and add nothing to the beauty (premultiplied, the EXR
  // convention): alpha is the coverage of geometry. false: the film is opaque (the sky is
  // rendered, alpha 1).
  bool transparent_background = false;
  SamplerChoice sampler = SamplerChoice::Style;
  // render.clamp: 0 off; else each contribution a path sample adds to the beauty (a light
  // reached, a next-event estimate, the water's in-scattering) is scaled down so that the sum
  // of its components is at most this (Cycles' sample clamp), at every bounce alike.
  double clamp = 0.0;
  // render.adaptive (render/adaptive.h): 0 off (every pixel takes spp samples); else a pixel
  // stops once the relative standard error of its mean is below this threshold, checked after
  // adaptive_min_spp samples and every 16 after, spp the most it takes.
  double adaptive_threshold = 0.0;
  int adaptive_min_spp = 16;
};

// The settings of `scene` (its render section over the defaults). Throws wc::Error naming
// "<file>: render.<key>".
RenderSettings read_render_settings(const Scene& scene);
RenderSettings read_render_settings(const Json& render, const std::string& file);
// Checks a resolution (from the scene or --resolution); throws UsageError-free wc::Error
// with `what` as the field.
void check_resolution(int w, int h, const std::string& what, bool usage);

const char* caustics_name(Caustics c);
const char* view_transform_name(ViewTransform v);
const char* filter_name(PixelFilter f);
const char* sampler_name(SamplerChoice s);

// Every setting that changes pixels, as JSON (for the settings hash).
Json render_settings_json(const RenderSettings& s);

}  // namespace wc
