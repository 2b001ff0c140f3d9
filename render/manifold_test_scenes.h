// Scenes and helpers shared by the caustics "manifold" tests (render/manifold_test.cpp,
// render/manifold_reflection_test.cpp).
#pragma once
#include <cstdint>
#include <numbers>
#include <vector>

#include "author/render_settings.h"
#include "author/scene.h"
#include "render/render.h"
#include "render/render_test_util.h"

namespace wc::manifold_test {

constexpr double kPiD = std::numbers::pi;
constexpr double kEta = 1.333;

// A square water surface of side `size` centred on the origin, heights amplitude * sin * cos
// on an n x n patch, a bed `depth` below (white), a black sky, no absorption unless set.
inline Scene water_scene(double size, double amplitude, double wavelength, int n, double depth) {
  Scene sc = test::wavy_water_scene("manifold", size, amplitude, wavelength, n, kEta);
  EnvironmentSettings& e = sc.environment;
  e.ground = true;
  e.ground_depth = depth;
  e.ground_color = {1, 1, 1};
  return sc;
}

inline LightSettings sun(double theta_deg, double intensity, double angle_deg) {
  LightSettings s;
  const double t = theta_deg * kPiD / 180;
  s.direction = {std::sin(t), 0, -std::cos(t)};
  s.intensity = intensity;
  s.angle_deg = angle_deg;
  return s;
}

inline std::vector<Rgb> frame(const Scene& sc, Caustics c, int spp, std::uint64_t seed, bool sobol,
                              int size = 16) {
  RenderSettings rs = test::tiny(size, size, spp, c, 12, seed);
  if (sobol) rs.sampler = SamplerChoice::Sobol;
  FrameRenderer fr(sc, rs);
  Film film;
  fr.render(1, film);
  return film.beauty;
}

inline double mean_luminance(const std::vector<Rgb>& v) {
  double m = 0;
  for (const Rgb& p : v) m += luminance(p) / double(v.size());
  return m;
}

}  // namespace wc::manifold_test
