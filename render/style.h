// A rendering style (`--style`, `render.style`; docs/rendering.md "Styles"). Each style is one
// file, style_NAME.cpp, defining `std::unique_ptr<Style> make_style_NAME()`, plus one line in
// styles.cpp's table. A style is either path traced (the integrator runs full path tracing and
// asks the style which material each surface gets) or primary-hit (the integrator traces camera
// rays only and the style shades each camera sample itself, tracing more rays through ctx if it
// wants); either may post-process the finished film (outlines, printed ranges).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/hit.h"

namespace wc {

class Bsdf;
class Camera;
class Film;
class LightSet;
class Sampler;
class World;
struct RenderSettings;
struct Scene;

enum class StyleKind { PathTraced, PrimaryHit };

// What a style can see while it shades: the frame's geometry (World::intersect/occluded), its
// lights, the camera and the settings.
struct ShadeContext {
  const World& world;
  const LightSet& lights;
  const Camera& camera;
  const RenderSettings& settings;
  int frame = 1;  // the frame being rendered (1-based)
};

class Style {
 public:
  virtual ~Style() = default;
  virtual StyleKind kind() const = 0;
  // True when shade() returns display colours (a normal map, a colour ramp): 8-bit images get
  // them as they are (no exposure, no view transform, no sRGB curve); EXR still gets them.
  virtual bool display_referred() const { return false; }
  // True when the style's samples come from the Owen-scrambled Sobol sequence by default
  // (render.sampler "style"); false: the independent PCG streams.
  virtual bool low_discrepancy() const { return false; }
  // PathTraced: the material a hit gets; `own` is the surface's own (for water: the foam mix of
  // the dielectric, already chosen). Returning `own` for water keeps refraction and absorption.
  virtual const Bsdf& material(const SurfaceHit& hit, const Bsdf& own) const {
    (void)hit;
    return own;
  }
  // PrimaryHit: the radiance of one camera sample (hit.valid false: the ray escaped).
  virtual Rgb shade(const ShadeContext& ctx, const Ray& ray, const SurfaceHit& hit,
                    Sampler& sampler) const {
    (void)ctx, (void)ray, (void)hit, (void)sampler;
    return {};
  }
  // After every sample of the frame: may change the film's beauty from its AOVs.
  virtual void post_process(const ShadeContext& ctx, Film& film) const { (void)ctx, (void)film; }
};

struct StyleEntry {
  const char* name;
  const char* summary;  // one line, for --help and docs
  std::unique_ptr<Style> (*make)();
};

// THE table of styles (styles.cpp), in display order.
const std::vector<StyleEntry>& style_table();
// "photoreal, clay, normals" (the table's names).
std::string style_names();
// True when `name` is in the table.
bool style_known(const std::string& name);
// A style by name; throws wc::Error "unknown style ...".
std::unique_ptr<Style> make_style(const std::string& name);
// The scene's own render.style (author/render_settings.h keeps it as written), checked against
// the table: throws wc::Error "<file>: render.style: unknown style 'x' (photoreal, ...)".
void check_scene_style(const Scene& scene);

}  // namespace wc
