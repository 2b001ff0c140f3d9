// A point light: radiant intensity I = intensity x color in every direction, so the irradiance
// at distance d facing it is I / d^2 (a delta light: no MIS).
// Scene keys (lights[i] with type "point"):
//   position   where it is ([0, 0, 10])
//   intensity  x color: I (1, [1, 1, 1])
#include <algorithm>
#include <cmath>

#include "author/scene.h"
#include "render/lights.h"

namespace wc {
namespace {

class PointLight final : public Light {
 public:
  PointLight(const Vec3f& position, const Rgb& intensity, float reference_distance)
      : position_(position),
        intensity_(intensity),
        reference2_(std::max(reference_distance * reference_distance, 1e-6f)) {}

  LightSample sample(const Vec3f& p, Vec2f u) const override {
    (void)u;
    LightSample s;
    const Vec3f d = position_ - p;
    const float d2 = dot(d, d);
    if (!(d2 > 0.f)) return s;  // at the light itself: nothing defined
    s.distance = std::sqrt(d2);
    s.wi = d / s.distance;
    s.L = intensity_ / d2;
    s.pdf = 1.f;
    s.delta = true;
    return s;
  }
  bool is_compact() const override { return true; }
  bool is_delta() const override { return true; }
  // The irradiance at the reference distance (the camera's look_at, see light_set.cpp).
  float power() const override { return luminance(intensity_) / reference2_; }

 private:
  Vec3f position_;
  Rgb intensity_;
  float reference2_;
};

}  // namespace

std::unique_ptr<Light> make_point(const Vec3f& position, const Rgb& intensity,
                                  float reference_distance) {
  return std::make_unique<PointLight>(position, intensity, reference_distance);
}

// lights[i] of type "point" (light_set.cpp's table): its keys as author/scene.cpp read them;
// power() sized by its distance to camera.look_at.
std::unique_ptr<Light> make_light_point(const LightSettings& l, const Scene& scene) {
  const float ref = float(length(l.position - scene.camera.look_at));
  return make_point(Vec3f(l.position), Rgb(l.color) * float(l.intensity), std::max(ref, 1e-3f));
}

}  // namespace wc
