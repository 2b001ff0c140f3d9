// Caustics "manifold", reflection onto the set (render/manifold_light.cpp off_surface,
// docs/rendering.md "Caustics"): a wall beside wavy water under a sun agrees with path
// tracing, and a point light reflected off flat water onto it gives the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/manifold_light.h"
#include "render/manifold_test_scenes.h"

namespace wc {
namespace {

using manifold_test::frame;
using manifold_test::kEta;
using manifold_test::kPiD;
using manifold_test::mean_luminance;
using manifold_test::sun;
using manifold_test::water_scene;

// (6) Reflection caustics on the set: a wall (a free-standing pillar of radius 3, white,
// its face at the lake's edge x = 2) beside wavy water (amplitude 0.02, wavelength 2: slopes
// up to 0.063, a crest's mirror focusing 2.5 away, so the wall, 0.3-2 from the water it
// sees reflected, lies before the folds), a black bed and sky, a 10 degree sun 65 degrees
// from the zenith shining towards the wall; the camera over the water looks at the wall
// only. The wall gets the sun directly and reflected off the water (Fresnel about 0.1 at
// that angle): "path" by BSDF sampling, "manifold" by its reflection connections (its BSDF
// paths that reflect off the water to the sun not counted).
Scene wall_by_the_lake(double ior, double top = 1.2) {
  Scene sc = water_scene(4.0, 0.02, 2.0, 81, 0.5);
  sc.environment.ground_color = {0, 0, 0};
  sc.environment.water_ior = ior;
  sc.set = Json::parse(R"([{"type": "pillar", "position": [5, 0], "radius": 3, "top": )" +
                       std::to_string(top) + R"(, "bottom": -1, "segments": 256,
                           "color": [0.8, 0.8, 0.8], "color2": [0.8, 0.8, 0.8]}])");
  sc.lights = {sun(65, 3, 10)};
  test::look(sc, {0, 0, 0.55}, {2, 0, 0.5}, 20, {0, 0, 1});
  return sc;
}

TEST(Manifold, ReflectionOntoAWallAgreesWithPathTracing) {
  const Scene sc = wall_by_the_lake(kEta);
  RenderSettings rs = test::tiny(16, 16, 1024, Caustics::Manifold, 6, 5);
  rs.sampler = SamplerChoice::Sobol;
  FrameRenderer fr(sc, rs);
  Film film;
  fr.render(1, film);
  const double m = mean_luminance(film.beauty);
  const double p = mean_luminance(frame(sc, Caustics::Path, 4096, 6, true));
  // The wall without the reflected light: water of index 1 reflects nothing (the bed is black).
  const double direct =
      mean_luminance(frame(wall_by_the_lake(1.0), Caustics::Manifold, 64, 7, true));
  EXPECT_NEAR(m, p, 0.02 * p);
  EXPECT_GT((p - direct) / p, 0.05);  // the reflected light's share: well past the tolerance
  const ManifoldStats st = manifold_reflection_stats(fr.direct_light());
  EXPECT_GT(st.connections, 0u);
  RecordProperty("wall_mean_manifold", std::to_string(m));
  RecordProperty("wall_mean_path", std::to_string(p));
  RecordProperty("wall_mean_direct", std::to_string(direct));
  RecordProperty("reflection_solutions_per_connection",
                 std::to_string(double(st.solutions) / double(st.connections)));
  RecordProperty("reflection_converged", std::to_string(double(st.converged) / double(st.solves)));
}

// (6a) The wall above the mirror's reach: a taller wall (top 3) seen at heights 1.9-2.4,
// where the ray towards the sun's mirror image lands beyond the water's far edge (x = -2: a
// wall point at z > 1.87) and meets the black ground, so next-event estimation makes no
// reflection connection there; the light the waves near that edge still reflect up to it (slopes
// to 0.063 turn the reflection by up to 7 degrees) is then the BSDF-sampled paths' to count
// (reflection_connected_lights: none), and "manifold" agrees with "path". Counting neither
// (the BSDF paths' sun left out wherever they reflect off a grid, as first built) lost it.
TEST(Manifold, ReflectionBeyondTheMirrorsReachCountedByTheBsdfPaths) {
  Scene sc = wall_by_the_lake(kEta, 3.0);
  test::look(sc, {0, 0, 0.55}, {2, 0, 1.97}, 6, {0, 0, 1});
  const double m = mean_luminance(frame(sc, Caustics::Manifold, 2048, 8, true));
  const double p = mean_luminance(frame(sc, Caustics::Path, 2048, 9, true));
  Scene dry = wall_by_the_lake(1.0, 3.0);
  test::look(dry, {0, 0, 0.55}, {2, 0, 1.97}, 6, {0, 0, 1});
  const double direct = mean_luminance(frame(dry, Caustics::Manifold, 64, 7, true));
  // Measured (seeds 8/9, 21/22, 31/32): manifold 0.22%, 0.25%, 0.09% under path; the
  // reflected share 1.77%, so leaving it out (manifold as the direct light alone, as first built)
  // fails by 3.5 tolerances.
  EXPECT_NEAR(m, p, 0.005 * p);
  EXPECT_GT((p - direct) / p, 0.015);  // the reflected light's share: 3x the tolerance
  RecordProperty("wall_mean_manifold", std::to_string(m));
  RecordProperty("wall_mean_path", std::to_string(p));
  RecordProperty("wall_mean_direct", std::to_string(direct));
}

// (6b) A point light reflected off flat water onto the wall, which no path tracer finds (a
// delta light seen through a specular bounce): the light of intensity I at (0.5, 0, 0.35),
// the wall point x = (2, 0, 0.5) seen through a 0.05 degree view, max_depth 1 (the wall's
// next-event estimate only). The wall gets E = I cos_d / r^2 directly and I F(theta) cos_r /
// r'^2 reflected (r' the distance to the light's mirror image, theta the incidence at the
// reflection point): L = albedo / pi (E_direct + E_reflected) within 0.3% (measured 0.231912
// against 0.231932); the reflected share is 4.0% (with the light below x, as here, a first
// version that asked the light to be above x as a refraction does had none of it).
TEST(Manifold, PointLightReflectedOffFlatWaterGivesTheClosedForm) {
  Scene sc = wall_by_the_lake(kEta);
  sc.surface.source = water_scene(4.0, 0, 1, 16, 0.5).surface.source;
  LightSettings pt;
  pt.type = "point";
  pt.position = {0.5, 0, 0.35};
  pt.intensity = 2;
  sc.lights = {pt};
  test::look(sc, {0, 0, 0.5}, {2, 0, 0.5}, 0.05, {0, 0, 1});
  FrameRenderer fr(sc, test::tiny(4, 4, 16, Caustics::Manifold, 1));
  Film film;
  fr.render(1, film);
  double L = 0, albedo = 0;
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    L += luminance(film.beauty[i]) / double(film.beauty.size());
    albedo += luminance(film.albedo[i]) / double(film.beauty.size());
  }
  const Vec3d x{2, 0, 0.5}, y{0.5, 0, 0.35}, img{0.5, 0, -0.35};
  const Vec3d to_l = y - x, to_i = img - x;
  const double Ed = 2 * (-to_l.x / length(to_l)) / dot(to_l, to_l);
  const Vec3d p = x + to_i * (x.z / (x.z - img.z));  // the reflection point on z = 0
  const double theta = std::acos(dot(normalize(y - p), Vec3d{0, 0, 1}));
  const double Er =
      2 * test::fresnel_reference(theta, kEta) * (-to_i.x / length(to_i)) / dot(to_i, to_i);
  const double expected = albedo / kPiD * (Ed + Er);
  EXPECT_NEAR(L, expected, 0.003 * expected);
  EXPECT_GT(Er / (Ed + Er), 0.01);  // the reflected share, past the tolerance
  const ManifoldStats st = manifold_reflection_stats(fr.direct_light());
  EXPECT_EQ(st.solutions, st.connections);  // one solution each
  RecordProperty("reflected_share", std::to_string(Er / (Ed + Er)));
  RecordProperty("wall_radiance", std::to_string(L));
  RecordProperty("expected", std::to_string(expected));
}

}  // namespace
}  // namespace wc
