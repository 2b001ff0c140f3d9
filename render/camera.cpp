// Pinhole and thin-lens camera (see camera.h; pbrt-v4 cameras.cpp, PerspectiveCamera).
#include "render/camera.h"

#include <cmath>

#include "core/error.h"
#include "render/sampler.h"

namespace wc {

Camera::Camera(const CameraSettings& c, int width, int height) : w_(width), h_(height) {
  pos_ = Vec3f(c.position);
  const Vec3d f = c.look_at - c.position;
  if (length(f) < 1e-12) throw Error("camera.look_at: equals the camera position");
  if (length(cross(f, c.up)) < 1e-9 * length(f) * length(c.up))
    throw Error("camera.up: must not be parallel to the viewing direction");
  const Vec3d fd = normalize(f);
  const Vec3d r = normalize(cross(fd, c.up));
  fwd_ = Vec3f(fd);
  right_ = Vec3f(r);
  up_ = Vec3f(cross(r, fd));
  tan_half_ = float(std::tan(c.fov_deg * kPi / 360.0));
  aspect_ = float(width) / float(height);
  lens_radius_ = float(c.aperture);
  focus_ = float(c.focus_distance > 0 ? c.focus_distance : length(f));
}

Ray Camera::generate(float fx, float fy, Vec2f lens, float time) const {
  const float x = (2.f * fx / float(w_) - 1.f) * tan_half_ * aspect_;
  const float y = (1.f - 2.f * fy / float(h_)) * tan_half_;
  Vec3f d = normalize(fwd_ + right_ * x + up_ * y);
  Ray ray;
  ray.o = pos_;
  ray.time = time;
  if (lens_radius_ > 0) {
    const Vec2f l = sample_uniform_disk(lens);
    const Vec3f focus_point = pos_ + d * (focus_ / dot(d, fwd_));
    ray.o = pos_ + (right_ * l.x + up_ * l.y) * lens_radius_;
    d = normalize(focus_point - ray.o);
  }
  ray.d = d;
  return ray;
}

bool Camera::project(const Vec3f& p, float& fx, float& fy) const {
  const Vec3f d = p - pos_;
  const float z = dot(d, fwd_);
  if (!(z > 1e-6f)) return false;
  const float x = dot(d, right_) / z, y = dot(d, up_) / z;
  fx = (x / (tan_half_ * aspect_) + 1.f) * 0.5f * float(w_);
  fy = (1.f - y / tan_half_) * 0.5f * float(h_);
  return true;
}

}  // namespace wc
