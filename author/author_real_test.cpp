// Authoring on real footage: a patch made from the lake-ripples clip (luminance decoded with
// OpenCV, heights from the low-passed luminance, velocities from OpenCV's Farneback flow,
// foam by the thesis's threshold rule, Section 4.5) stands in for a reconstruction. The
// properties checked are the ones that must hold for any real patch: meshes with no flipped
// or degenerate triangles and unit normals, (s,t) and foam in [0,1], circular resampling that
// keeps each velocity's length, objects that stay on the grid and drift with the flow: with a
// global flow G added (Section 4.4), every frame the duck moves by G plus the real water's
// velocity sampled bilinearly where it is (eqs. 4.11-4.19), from an independent replay of the
// path on the patch without the global flow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <opencv2/videoio.hpp>

#include "author/circular_resample.h"
#include "author/operations.h"
#include "author/ply_writer.h"
#include "author/scene.h"
#include "author/subdivide_test_util.h"
#include "author/surface_author.h"

namespace wc {
namespace {

constexpr int kFrames = 12;

// Frames of the clip as PatchFrames; empty when the clip cannot be read.
std::vector<PatchFrame> lake_frames() {
  cv::VideoCapture cap(std::string(WATERCAST_SHARED_DATA) + "/video/lake_ripples_100x100.mp4");
  std::vector<cv::Mat> grey;
  cv::Mat bgr, g, f;
  while (int(grey.size()) < kFrames + 1 && cap.read(bgr)) {
    cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
    g.convertTo(f, CV_32F, 1.0 / 255.0);
    grey.push_back(f.clone());
  }
  std::vector<PatchFrame> out;
  if (int(grey.size()) < kFrames + 1) return out;
  for (int t = 0; t < kFrames; ++t) {
    cv::Mat blur, flow, a, b;
    cv::GaussianBlur(grey[t], blur, cv::Size(0, 0), 1.5);
    grey[t].convertTo(a, CV_8U, 255.0);
    grey[t + 1].convertTo(b, CV_8U, 255.0);
    cv::calcOpticalFlowFarneback(a, b, flow, 0.5, 3, 15, 3, 5, 1.2, 0);
    const double m = cv::mean(blur)[0];
    PatchFrame p(blur.cols, blur.rows);
    for (int y = 0; y < blur.rows; ++y)
      for (int x = 0; x < blur.cols; ++x) {
        p.height(x, y) = float(blur.at<float>(y, x) - m);
        p.sfs(x, y) = p.height(x, y);
        const cv::Vec2f v = flow.at<cv::Vec2f>(y, x);
        p.u(x, y) = v[0];
        p.v(x, y) = v[1];
        const float lum = grey[t].at<float>(y, x);
        p.foam(x, y) = lum > 0.5f ? (lum - 0.5f) / 0.5f : 0.0f;  // Section 4.5, threshold 0.5
      }
    out.push_back(std::move(p));
  }
  return out;
}

PatchSourcePtr lake() {
  static const PatchSourcePtr src = [] {
    auto f = lake_frames();
    return f.empty() ? PatchSourcePtr() : std::make_shared<MemoryPatchSource>(std::move(f), 10.0);
  }();
  return src;
}

void check_mesh_sane(const Mesh& m, const Vec3d& up) {
  for (const auto& t : m.triangles) {
    const Vec3d a(m.position[t[0]]), b(m.position[t[1]]), c(m.position[t[2]]);
    const Vec3d n = cross(b - a, c - a);
    ASSERT_GT(length(n), 1e-12) << "degenerate triangle";
    ASSERT_GT(dot(n, up), 0) << "flipped triangle";
  }
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    ASSERT_NEAR(length(Vec3d(m.normal[i])), 1.0, 1e-4);
    ASSERT_GT(dot(Vec3d(m.normal[i]), up), 0.5);
    ASSERT_GE(m.st[i].x, 0.0f);
    ASSERT_LE(m.st[i].x, 1.0f);
    ASSERT_GE(m.st[i].y, 0.0f);
    ASSERT_LE(m.st[i].y, 1.0f);
    ASSERT_GE(m.foam[i], 0.0f);
    ASSERT_LE(m.foam[i], 1.0f);
  }
}

TEST(AuthorReal, RiverBendFromRealFootage) {
  const PatchSourcePtr src = lake();
  ASSERT_TRUE(src) << "cannot read " WATERCAST_SHARED_DATA
                      "/video/lake_ripples_100x100.mp4 (the shared data set)";
  Scene s;
  s.file = "real.json";
  s.fps = 10;
  const PatchSourcePtr looped = make_loop(src, 3);
  const PatchSourcePtr water = make_blend(looped, make_cyclic_shift(looped, 4), BlendAxis::X, 30);
  const double gx = 1.5, gy = 0.25;  // the global flow, px/frame
  s.surface.source = make_global_flow(water, gx, gy);
  s.frames = {1, s.surface.source->frames()};
  s.surface.base.kind = BaseKind::Strip;
  for (int k = 0; k <= 12; ++k)
    s.surface.base.path.push_back(
        {3.0 * std::cos(M_PI * k / 12), 3.0 * std::sin(M_PI * k / 12), 0});
  s.surface.base.width = 1.2;
  s.surface.shape.height_scale = 0.1;
  s.surface.shape.fps = 10;
  s.surface.shape.placement.rotation_deg = {0, 0, 30};
  s.surface.subdivision = 1;
  SurfaceAuthor sa(s);
  ObjectSpec duck;
  duck.name = "duck";
  duck.grid = {20, 50};
  s.objects.push_back(duck);
  ObjectSimulator sim(s.objects, sa.base(), s.surface.shape, "objects");
  const double w = sa.base().width, h = sa.base().height;
  double drift_x = 0, drift_y = 0, local_x = 0, local_y = 0;
  int steps = 0;
  for (int t = 1; t <= s.frames.last; ++t) {
    const PatchFrame& f = sa.load(t);
    sa.build();
    check_mesh_sane(sa.mesh(), {0, 0, 1});
    const Vec2d before = sim.poses(sa.shaped())[0].grid;
    sim.advance(f.u, f.v);
    const ObjectPose after = sim.poses(sa.shaped())[0];
    // The replay: the water's own velocity at the duck (bilinear), plus G, clamped to the grid.
    const PatchFrame l = water->frame(t);
    const double lu = l.u.sample(float(before.x), float(before.y));
    const double lv = l.v.sample(float(before.x), float(before.y));
    const double ex = std::clamp(before.x + lu + gx, 0.0, w - 1);
    const double ey = std::clamp(before.y + lv + gy, 0.0, h - 1);
    EXPECT_NEAR(after.grid.x, ex, 1e-5) << "frame " << t;
    EXPECT_NEAR(after.grid.y, ey, 1e-5) << "frame " << t;
    ASSERT_LT(ex, w - 1) << "the duck reached the grid's end: the replay would test the clamp";
    drift_x += after.grid.x - before.x, drift_y += after.grid.y - before.y;
    local_x += lu, local_y += lv;
    ++steps;
    // Eq. 4.20: the object is on the shaped surface.
    const Vec3d on = map_to_surface(sa.shaped(), after.grid.x, after.grid.y);
    EXPECT_LT(length(on - after.position), 1e-9);
  }
  // Mean drift = G + the mean velocity of the water the duck met; the real water moves it
  // (otherwise the replay would only test G).
  std::printf(
      "[ measure  ] duck: mean drift (%.3f, %.3f) px/frame = global flow (%.2f, %.2f) + water "
      "met (%.3f, %.3f)\n",
      drift_x / steps, drift_y / steps, gx, gy, local_x / steps, local_y / steps);
  EXPECT_NEAR(drift_x / steps, gx + local_x / steps, 1e-5);
  EXPECT_NEAR(drift_y / steps, gy + local_y / steps, 1e-5);
  EXPECT_GT(std::hypot(local_x, local_y) / steps, 0.01);
}

TEST(AuthorReal, CircularResamplingKeepsEachVelocitysLength) {
  const PatchSourcePtr src = lake();
  ASSERT_TRUE(src) << "cannot read " WATERCAST_SHARED_DATA
                      "/video/lake_ripples_100x100.mp4 (the shared data set)";
  CircularSpec cs;
  cs.cx = 49.5, cs.cy = 49.5, cs.radius = 45, cs.segments = 180;
  const PatchFrame rect = src->frame(5);
  const PatchFrame polar = circular_resample(rect, cs);
  double worst = 0, mean_speed = 0;
  int n = 0;
  for (int j = 0; j < polar.rows(); ++j)
    for (int i = 0; i < polar.width(); ++i) {
      const double r = cs.radius * j / (polar.rows() - 1), th = 2 * M_PI * i / polar.width();
      const float x = float(cs.cx + r * std::cos(th)), y = float(cs.cy + r * std::sin(th));
      const double want = std::hypot(rect.u.sample(x, y), rect.v.sample(x, y));
      worst = std::max(worst, std::fabs(std::hypot(polar.u(i, j), polar.v(i, j)) - want));
      mean_speed += want;
      ++n;
    }
  EXPECT_GT(mean_speed / n, 0.01) << "the clip moves";
  EXPECT_LT(worst, 1e-4);
  // The disc shaped and subdivided: closed round, upward, unit normals.
  BaseSpec disc;
  disc.kind = BaseKind::Disc;
  disc.outer_radius = 1.5;
  const BaseGrid base = make_base_grid(disc, polar.width(), polar.rows(), "disc");
  ShapeSettings ss;
  ss.height_scale = 0.2;
  ShapedGrid g;
  shape_frame(base, polar.height, polar.u, polar.v, polar.foam, ss, g);
  check_mesh_sane(test::subdivided(base, g, 1), {0, 0, 1});
}

}  // namespace
}  // namespace wc
