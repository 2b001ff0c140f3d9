// Objects at render quality (issue 12): floating objects on the written (subdivided) mesh,
// headings that follow a smoothed flow with a turn-rate limit, reeds as damped springs in
// seconds (the same motion at 25 and 50 fps, the analytic overshoot of a step), measured on
// the example scenes with ducks and reeds (scenes/demo.json, scenes/lake_reeds.json).
#include "author/objects.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "author/authored_frames.h"
#include "author/demo_scene_test_util.h"
#include "author/surface_author.h"
#include "author/test_water.h"

namespace wc {
namespace {

using test_support::TempDir;

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double point_triangle_distance(Vec3d p, Vec3d a, Vec3d b, Vec3d c) {
  const Vec3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return length(p - a);
  const Vec3d bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return length(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return length(p - (a + ab * (d1 / (d1 - d3))));
  const Vec3d cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return length(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return length(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double den = 1 / (va + vb + vc);
  return length(p - (a + ab * (vb * den) + ac * (vc * den)));
}

// The distance from p to the nearest triangle of the mesh (brute force near p).
double distance_to_mesh(const Mesh& m, Vec3d p) {
  double best = std::numeric_limits<double>::max();
  for (const auto& t : m.triangles) {
    const Vec3d a(m.position[std::size_t(t[0])]);
    if (length(a - p) > 0.2) continue;
    best = std::min(best, point_triangle_distance(p, a, Vec3d(m.position[std::size_t(t[1])]),
                                                  Vec3d(m.position[std::size_t(t[2])])));
  }
  return best;
}

double heading_deg(const Quat& q) {
  const Vec3d f = quat_rotate(q, {1, 0, 0});
  return std::atan2(f.y, f.x) * 180 / M_PI;
}

double turn_deg(double a, double b) {
  return std::fabs(std::remainder(b - a, 360.0));
}

struct Stats {
  double median = 0, max = 0;
};
Stats stats_of(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  s.max = *std::max_element(v.begin(), v.end());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  s.median = v[v.size() / 2];
  return s;
}

// The ducks of scenes/demo.json (the stream with rubber ducks) over every frame: distance to the
// written mesh and turns.
TEST(Objects, DucksRideTheWrittenMeshAndTurnSmoothly) {
  TempDir dir("objects_test");
  const Scene scene = test::demo_scene("demo.json", dir.path);
  ASSERT_EQ(scene.objects.size(), 3u);
  ASSERT_EQ(scene.surface.subdivision, 1);
  SurfaceAuthor sa(scene);
  ObjectSimulator sim(scene.objects, sa.base(), scene.surface.shape, "objects");
  // The same ducks as before this change: heading from the raw velocity, no turn limit.
  std::vector<ObjectSpec> raw_specs = scene.objects;
  for (ObjectSpec& s : raw_specs) s.heading_smoothing_s = 0, s.max_turn_rate_deg = 1e5;
  ObjectSimulator raw(raw_specs, sa.base(), scene.surface.shape, "objects");
  double worst_mesh = 0, worst_grid = 0, mean_grid = 0;
  int n = 0;
  std::vector<double> turns, raw_turns;
  std::vector<double> last(3, NAN), raw_last(3, NAN);
  for (int t = scene.frames.first; t <= scene.frames.last; ++t) {
    const PatchFrame& f = sa.load(t);
    sim.update_bend(f.u, f.v);
    raw.update_bend(f.u, f.v);
    sa.build();
    const auto on_mesh = sim.poses(sa.shaped(), sa.mesh());
    const auto on_grid = sim.poses(sa.shaped());
    const auto raw_poses = raw.poses(sa.shaped(), sa.mesh());
    for (std::size_t k = 0; k < 3; ++k) {
      if (t % 8 == 1) {  // the distance, every eighth frame (brute force)
        worst_mesh = std::max(worst_mesh, distance_to_mesh(sa.mesh(), on_mesh[k].position));
        const double g = distance_to_mesh(sa.mesh(), on_grid[k].position);
        worst_grid = std::max(worst_grid, g);
        mean_grid += g;
        ++n;
      }
      const double h = heading_deg(on_mesh[k].rotation), hr = heading_deg(raw_poses[k].rotation);
      if (!std::isnan(last[k])) turns.push_back(turn_deg(last[k], h));
      if (!std::isnan(raw_last[k])) raw_turns.push_back(turn_deg(raw_last[k], hr));
      last[k] = h, raw_last[k] = hr;
    }
    sim.advance(f.u, f.v);
    raw.advance(f.u, f.v);
  }
  const Stats s = stats_of(turns), r = stats_of(raw_turns);
  std::printf(
      "[ measure  ] demo.json ducks: distance to the written mesh (level 1) %.3f mm at most "
      "(on the bilinear grid: mean %.2f mm, max %.2f mm); heading turn a frame: median %.2f°, "
      "max %.1f° (raw velocity heading: median %.2f°, max %.1f°)\n",
      worst_mesh * 1e3, mean_grid / n * 1e3, worst_grid * 1e3, s.median, s.max, r.median, r.max);
  EXPECT_LE(worst_mesh, 0.5e-3);
  EXPECT_GT(worst_grid, 0.2e-3);  // the measure sees the bilinear grid's error
  EXPECT_GT(worst_grid, 50 * worst_mesh);
  EXPECT_LE(s.median, 5.0);
  EXPECT_LE(s.max, 45.0);
  EXPECT_GT(r.max, 45.0);  // and the raw heading's jumps
}

// A rectangle of W x H pixels of 0.01 world units, a uniform flow of world velocity
// vel(seconds) (world units a second), at `fps`; the object's state each frame.
template <typename Vel, typename Rec>
void run_uniform_flow(const ObjectSpec& spec, double fps, double seconds, Vel vel, Rec record) {
  const int W = 40, H = 40;
  const double px = 0.01;
  BaseSpec b;
  b.size_x = px * (W - 1), b.size_y = px * (H - 1);
  const BaseGrid base = make_base_grid(b, W, H, "base");
  ShapeSettings ss;
  ss.fps = fps;
  ObjectSimulator sim({spec}, base, ss, "objects");
  const int frames = int(std::lround(seconds * fps)) + 1;
  Field u(W, H), v(W, H), zero(W, H, 0.0f);
  ShapedGrid g;
  for (int t = 1; t <= frames; ++t) {
    const Vec3d w = vel((t - 1) / fps);
    u.fill(float(w.x / (fps * px)));
    v.fill(float(-w.y / (fps * px)));  // rows run along -y
    sim.update_bend(u, v);
    shape_frame(base, zero, u, v, zero, ss, g);
    record((t - 1) / fps, sim.poses(g)[0]);
    sim.advance(zero, zero);  // stays in place
  }
}

TEST(Objects, ReedIsTheSameSpringAtAnyFrameRate) {
  ObjectSpec reed;
  reed.kind = ObjectKind::Anchored;
  reed.grid = {20, 20};
  reed.max_bend_deg = 40;
  reed.speed_ref = 0.2;
  reed.natural_frequency_hz = 1.2;
  reed.damping_ratio = 0.4;
  auto flow = [](double s) {
    return Vec3d{0.3 * std::sin(2 * M_PI * 0.7 * s) + 0.25 * std::tanh(8 * (s - 1)),
                 0.15 * std::cos(2 * M_PI * 0.4 * s), 0};
  };
  std::vector<Vec3d> tip25, tip50;
  run_uniform_flow(reed, 25, 4.0, flow,
                   [&](double, const ObjectPose& p) { tip25.push_back(p.tip); });
  run_uniform_flow(reed, 50, 4.0, flow,
                   [&](double, const ObjectPose& p) { tip50.push_back(p.tip); });
  ASSERT_EQ(tip50.size(), 2 * tip25.size() - 1);
  double worst = 0, swing = 0;
  for (std::size_t k = 0; k < tip25.size(); ++k) {
    worst = std::max(worst, length(tip25[k] - tip50[2 * k]));
    if (k > 0) swing = std::max(swing, length(tip25[k] - tip25[k - 1]));
  }
  // The old per-frame lag (response 0.4) on the same flow, for comparison: emulated with the
  // spring made stiff (it then follows its target) and the lag applied here.
  auto lagged = [&](double fps) {
    ObjectSpec stiff = reed;
    stiff.natural_frequency_hz = 500, stiff.damping_ratio = 1;
    std::vector<Vec3d> out;
    Vec3d b{0, 0, 0}, root;
    bool first = true;
    run_uniform_flow(stiff, fps, 4.0, flow, [&](double, const ObjectPose& p) {
      const Vec3d target = p.tip - p.position;
      b = first ? target : b + (target - b) * 0.4;
      first = false;
      out.push_back(b);
    });
    return out;
  };
  const auto l25 = lagged(25), l50 = lagged(50);
  double lag_worst = 0;
  for (std::size_t k = 0; k < l25.size(); ++k)
    lag_worst = std::max(lag_worst, length(l25[k] - l50[2 * k]));
  std::printf(
      "[ measure  ] reed spring (1.2 Hz, damping 0.4), 4 s of changing flow: tip at 25 vs 50 fps "
      "at equal times within %.2e world units (stalk 1, largest step a frame %.3f); the old "
      "per-frame lag (response 0.4) differs by %.3f\n",
      worst, swing, lag_worst);
  // The target is interpolated linearly between frames: 0.5% of the stalk (0.3°) at 25 fps.
  EXPECT_LE(worst, 5e-3);
  EXPECT_GT(lag_worst, 10 * worst);
}

TEST(Objects, ReedStepResponseIsTheAnalyticSpring) {
  // A flow switched on after the first frame: the tilt overshoots its target by
  // exp(-pi z / sqrt(1 - z^2)) at t = pi / (w sqrt(1 - z^2)) (the target ramps in over the
  // first 1/fps, so a high frame rate keeps it a step).
  ObjectSpec reed;
  reed.kind = ObjectKind::Anchored;
  reed.grid = {20, 20};
  reed.max_bend_deg = 30;
  reed.speed_ref = 0.2;
  reed.natural_frequency_hz = 2.0;
  reed.damping_ratio = 0.5;
  double peak = 0, peak_t = 0, final_bend = 0;
  run_uniform_flow(
      reed, 1000, 3.0,
      [](double s) {
        return Vec3d{s > 0 ? 0.5 : 0.0, 0, 0};
      },
      [&](double t, const ObjectPose& p) {
        if (p.bend_deg > peak) peak = p.bend_deg, peak_t = t;
        final_bend = p.bend_deg;
      });
  const double target = 30 * std::tanh(0.5 / 0.2);
  const double z = 0.5, w = 2 * M_PI * 2.0;
  const double overshoot = std::exp(-M_PI * z / std::sqrt(1 - z * z));
  const double t_peak = M_PI / (w * std::sqrt(1 - z * z));
  std::printf("[ measure  ] reed step: overshoot %.4f (analytic %.4f) at %.4f s (%.4f s)\n",
              peak / target - 1, overshoot, peak_t, t_peak);
  EXPECT_NEAR(peak / target - 1, overshoot, 0.005);
  EXPECT_NEAR(peak_t, t_peak, 0.003);
  EXPECT_NEAR(final_bend, target, 0.01);
}

TEST(Objects, HeadingIsTheSameAtAnyFrameRateAndTurnsAtMostItsRate) {
  ObjectSpec duck;
  duck.grid = {20, 20};
  duck.heading = Heading::Flow;
  duck.heading_smoothing_s = 0.3;
  duck.max_turn_rate_deg = 90;
  // The flow turns at 60°/s, then reverses (a 180° turn the limit spreads over 2 s).
  auto flow = [](double s) {
    const double a = s < 2 ? M_PI / 3 * s : M_PI / 3 * 2 + M_PI;
    return Vec3d{0.2 * std::cos(a), 0.2 * std::sin(a), 0};
  };
  std::vector<double> h25, h50;
  run_uniform_flow(duck, 25, 4.0, flow,
                   [&](double, const ObjectPose& p) { h25.push_back(heading_deg(p.rotation)); });
  run_uniform_flow(duck, 50, 4.0, flow,
                   [&](double, const ObjectPose& p) { h50.push_back(heading_deg(p.rotation)); });
  double worst = 0, fastest = 0;
  for (std::size_t k = 0; k < h25.size(); ++k) {
    worst = std::max(worst, turn_deg(h25[k], h50[2 * k]));
    if (k > 0) fastest = std::max(fastest, turn_deg(h25[k - 1], h25[k]) * 25);
  }
  std::printf(
      "[ measure  ] heading (smoothing 0.3 s, limit 90°/s): 25 vs 50 fps within %.2f°, fastest "
      "turn %.1f°/s\n",
      worst, fastest);
  EXPECT_LE(worst, 3.0);
  EXPECT_LE(fastest, 90.0 + 1e-6);
  EXPECT_GE(fastest, 89.0);  // the reversal is rate-limited, not smoothed away
}

// The reeds of scenes/lake_reeds.json: tip speed and the swing of the stalk in one frame.
TEST(Objects, LakeReedsSwayAsSprings) {
  TempDir dir("objects_test");
  const Scene scene = test::demo_scene("lake_reeds.json", dir.path);
  ASSERT_EQ(scene.objects.size(), 18u);
  const std::size_t n = scene.objects.size();
  SurfaceAuthor sa(scene);
  ObjectSimulator sim(scene.objects, sa.base(), scene.surface.shape, "objects");
  std::vector<ObjectSpec> stiff = scene.objects;  // follows its target: the old lag on top
  for (ObjectSpec& s : stiff) s.natural_frequency_hz = 100, s.damping_ratio = 1, s.response = 0;
  ObjectSimulator target(stiff, sa.base(), scene.surface.shape, "objects");
  const double fps = scene.fps;
  double speed = 0, swing = 0, old_speed = 0, old_swing = 0;
  std::vector<Vec3d> last(n), old_b(n), old_last(n);
  for (int t = scene.frames.first; t <= scene.frames.last; ++t) {
    const PatchFrame& f = sa.load(t);
    sim.update_bend(f.u, f.v);
    target.update_bend(f.u, f.v);
    sa.build(false);
    const auto p = sim.poses(sa.shaped()), q = target.poses(sa.shaped());
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3d stalk = p[k].tip - p[k].position;
      const Vec3d aim = q[k].tip - q[k].position;
      old_b[k] = t == scene.frames.first ? aim : old_b[k] + (aim - old_b[k]) * 0.4;
      if (t > scene.frames.first) {
        speed = std::max(speed, length(stalk - last[k]) * fps);
        swing = std::max(
            swing, std::acos(std::clamp(dot(normalize(stalk), normalize(last[k])), -1.0, 1.0)));
        old_speed = std::max(old_speed, length(old_b[k] - old_last[k]) * fps);
        old_swing = std::max(
            old_swing,
            std::acos(std::clamp(dot(normalize(old_b[k]), normalize(old_last[k])), -1.0, 1.0)));
      }
      last[k] = stalk, old_last[k] = old_b[k];
    }
    sim.advance(f.u, f.v);
    target.advance(f.u, f.v);
  }
  std::printf(
      "[ measure  ] lake_reeds.json: reed tips at most %.2f world units/s, stalk turns at most "
      "%.1f° a frame (the old per-frame lag 0.4: %.2f units/s, %.1f°)\n",
      speed, swing * 180 / M_PI, old_speed, old_swing * 180 / M_PI);
  EXPECT_LT(speed, old_speed);
  EXPECT_LT(swing, old_swing);
  EXPECT_LE(swing * 180 / M_PI, 10.0);
}

// A looping scene's reeds sway periodically (AuthoredFrames passes their springs through the
// loop before frame 1): the step from the last frame's tips to the first's is like any other
// frame's; with the springs started at rest in frame 1 (Scene::loops off) it is not.
TEST(Objects, LoopingSceneReedsSwayPeriodically) {
  TempDir dir("objects_test");
  Scene scene = test::demo_scene("lake_reeds.json", dir.path);
  ASSERT_TRUE(scene.loops);
  auto wrap_over_median = [&](const Scene& sc) {
    AuthoredFrames af(sc);
    std::vector<std::vector<Vec3d>> tips;
    for (int t = sc.frames.first; t <= sc.frames.last; ++t) {
      af.visit(t, FrameUse::Poses);
      std::vector<Vec3d> f;
      for (const ObjectPose& p : af.poses()) f.push_back(p.tip);
      tips.push_back(f);
    }
    auto step = [&](std::size_t a, std::size_t b) {
      double m = 0;
      for (std::size_t k = 0; k < tips[a].size(); ++k)
        m = std::max(m, length(tips[b][k] - tips[a][k]));
      return m;
    };
    std::vector<double> steps;
    for (std::size_t t = 0; t + 1 < tips.size(); ++t) steps.push_back(step(t, t + 1));
    std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
    return step(tips.size() - 1, 0) / steps[steps.size() / 2];
  };
  const double periodic = wrap_over_median(scene);
  scene.loops = false;
  const double once = wrap_over_median(scene);
  std::printf(
      "[ measure  ] lake_reeds.json: the reeds' wrap step %.2fx the median step (%.2fx "
      "with the springs started at rest in frame 1)\n",
      periodic, once);
  EXPECT_LE(periodic, 1.5);
  EXPECT_GT(once, 2 * periodic);
}

}  // namespace
}  // namespace wc
