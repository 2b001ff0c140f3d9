// render/camera.cpp: the central ray, the field of view, projection as the inverse of
// generation, the thin lens's focus.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "render/camera.h"

namespace wc {
namespace {

CameraSettings settings() {
  CameraSettings c;
  c.position = {1, -5, 3};
  c.look_at = {0, 0, 0.5};
  c.fov_deg = 40;
  return c;
}

TEST(Camera, CentreRayLooksAtTheTarget) {
  const Camera cam(settings(), 64, 36);
  const Ray r = cam.generate(32, 18, {0.5f, 0.5f}, 0.5f);
  const Vec3f want = normalize(Vec3f(-1, 5, -2.5));
  EXPECT_NEAR(dot(r.d, want), 1.0, 1e-6);
  EXPECT_NEAR(length(r.o - Vec3f(1, -5, 3)), 0, 1e-6);
}

TEST(Camera, VerticalFieldOfView) {
  const Camera cam(settings(), 64, 36);
  const Ray top = cam.generate(32, 0, {}, 0.5f), bottom = cam.generate(32, 36, {}, 0.5f);
  EXPECT_NEAR(std::acos(dot(top.d, bottom.d)) * 180 / kPi, 40.0, 1e-3);
  // The top of the image is towards the camera's up (the world's +z here).
  EXPECT_GT(top.d.z, bottom.d.z);
  const Ray right = cam.generate(64, 18, {}, 0.5f), left = cam.generate(0, 18, {}, 0.5f);
  const Vec3f side = cross(cam.forward(), Vec3f(0, 0, 1));
  EXPECT_GT(dot(right.d, side), dot(left.d, side));
}

TEST(Camera, ProjectInvertsGenerate) {
  const Camera cam(settings(), 64, 36);
  for (float fx : {0.5f, 10.25f, 63.f})
    for (float fy : {0.f, 17.5f, 35.f}) {
      const Ray r = cam.generate(fx, fy, {}, 0.5f);
      float x, y;
      ASSERT_TRUE(cam.project(r.o + r.d * 7.f, x, y));
      EXPECT_NEAR(x, fx, 1e-3);
      EXPECT_NEAR(y, fy, 1e-3);
    }
  float x, y;
  EXPECT_FALSE(cam.project(Vec3f(1, -6, 3.2f), x, y));  // behind
}

TEST(Camera, ThinLensFocusesAtTheFocusDistance) {
  CameraSettings c = settings();
  c.aperture = 0.2;
  c.focus_distance = 4;
  const Camera cam(c, 64, 36);
  const Ray a = cam.generate(20, 10, {0.1f, 0.2f}, 0.5f),
            b = cam.generate(20, 10, {0.9f, 0.7f}, 0.5f);
  EXPECT_GT(length(a.o - b.o), 0.05f);
  // Both pass through the pinhole ray's point at depth 4 along the view axis.
  const Ray p = Camera(settings(), 64, 36).generate(20, 10, {}, 0.5f);
  const Vec3f target = p.o + p.d * (4.f / dot(p.d, cam.forward()));
  for (const Ray& r : {a, b}) {
    const float t = dot(target - r.o, cam.forward()) / dot(r.d, cam.forward());
    EXPECT_NEAR(length(r.o + r.d * t - target), 0, 1e-4);
  }
}

TEST(Camera, RejectsUpAlongTheView) {
  CameraSettings c = settings();
  c.up = c.look_at - c.position;
  EXPECT_THROW(Camera(c, 10, 10), Error);
}

}  // namespace
}  // namespace wc
