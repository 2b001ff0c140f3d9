// The lights of a scene and light selection for next-event estimation; THE table of light
// types: one line per type, each made by its own file (light_NAME.cpp, make_light_NAME from the
// entry's LightSettings, author/light_settings.h). Adding a light: write light_NAME.cpp, declare
// its make_light_NAME and add its line here (its keys: a line in author/light_settings.cpp).
// Scene keys:
//   lights       every entry (light_sun.cpp, light_point.cpp); an EMPTY list means no light
//                but the environment (a scene without the key has one default sun, as
//                author/scene.cpp sets)
//   environment  hdri / hdri_strength / hdri_rotation (light_hdri.cpp) when hdri is set,
//                else sky_zenith / sky_horizon (light_sky.cpp)
//   camera.look_at  the reference point sizing a point light's selection weight
// Next-event estimation samples every light once (lights.h, the strategy); selection by power
// (sample, pdf: each light with probability power() / sum of powers) serves the downwelling
// estimate and tests. Lights that emit nothing (power 0) are left out.
#include <numeric>

#include "author/scene.h"
#include "core/error.h"
#include "render/lights.h"
#include "render/sampler.h"
#include "render/texture.h"

namespace wc {

std::unique_ptr<Light> make_light_sun(const LightSettings& l, const Scene& scene);
std::unique_ptr<Light> make_light_point(const LightSettings& l, const Scene& scene);

namespace {

struct LightEntry {
  const char* type;  // lights[i].type
  std::unique_ptr<Light> (*make)(const LightSettings& l, const Scene& scene);
};

const LightEntry kLights[] = {
    {"sun", make_light_sun},
    {"point", make_light_point},
};

std::unique_ptr<Light> make_scene_light(const LightSettings& l, const Scene& scene) {
  for (const LightEntry& e : kLights)
    if (l.type == e.type) return e.make(l, scene);
  throw Error(scene.file.string() + ": lights: unknown type \"" + l.type + "\"");
}

std::vector<std::unique_ptr<Light>> scene_lights(const Scene& scene) {
  std::vector<std::unique_ptr<Light>> out;
  for (const LightSettings& l : scene.lights) out.push_back(make_scene_light(l, scene));
  const EnvironmentSettings& e = scene.environment;
  if (!e.hdri.empty()) {
    auto map = std::make_shared<const Texture>(e.hdri);
    out.push_back(make_hdri(std::move(map), float(e.hdri_strength), float(e.hdri_rotation_deg)));
  } else {
    out.push_back(make_sky(Rgb(e.sky_zenith), Rgb(e.sky_horizon)));
  }
  return out;
}

}  // namespace

LightSet::LightSet(const Scene& scene) : LightSet(scene_lights(scene)) {}

LightSet::LightSet(std::vector<std::unique_ptr<Light>> lights) {
  for (auto& l : lights)
    if (l && l->power() > 0.f) lights_.push_back(std::move(l));
  double total = 0;
  for (const auto& l : lights_) total += l->power();
  cdf_.reserve(lights_.size());
  double acc = 0;
  for (const auto& l : lights_) {
    acc += l->power();
    cdf_.push_back(float(acc / total));
  }
  if (!cdf_.empty()) cdf_.back() = 1.f;
}

LightSample LightSet::sample(const Vec3f& p, float u_select, Vec2f u) const {
  if (lights_.empty()) return {};
  std::size_t i = 0;
  while (i + 1 < cdf_.size() && u_select >= cdf_[i]) ++i;
  const float select = cdf_[i] - (i > 0 ? cdf_[i - 1] : 0.f);
  LightSample s = lights_[i]->sample(p, u);
  s.pdf *= select;
  return s;
}

Rgb LightSet::escaped_mis(const Vec3f& wi, float bsdf_pdf, bool specular,
                          std::uint64_t leave_out) const {
  Rgb le{};
  for (std::size_t i = 0; i < lights_.size(); ++i) {
    if (i < 64 && (leave_out >> i & 1)) continue;
    const Rgb e = lights_[i]->eval_escaped(wi);
    if (!is_black(e)) le += e * (specular ? 1.f : power_heuristic(bsdf_pdf, strategy_pdf(i, wi)));
  }
  return le;
}

Rgb LightSet::escaped(const Vec3f& wi) const {
  Rgb sum{};
  for (const auto& l : lights_) sum += l->eval_escaped(wi);
  return sum;
}

float LightSet::pdf(const Vec3f& wi) const {
  float sum = 0.f;
  for (std::size_t i = 0; i < lights_.size(); ++i) {
    if (lights_[i]->is_delta()) continue;
    const float select = cdf_[i] - (i > 0 ? cdf_[i - 1] : 0.f);
    sum += select * lights_[i]->pdf(wi);
  }
  return sum;
}

}  // namespace wc
