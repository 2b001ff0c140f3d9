// The camera (scene key `camera`, docs/scenes.md): a pinhole, or a thin lens of radius
// `aperture` focused at `focus_distance` (0: the look-at distance); vertical field of view
// `fov`. Film coordinates are pixels: x to the right, y downward, (0, 0) the top-left corner of
// the image, pixel (i, j) covering [i, i+1) x [j, j+1).
#pragma once
#include "author/scene.h"
#include "render/hit.h"

namespace wc {

class Camera {
 public:
  Camera(const CameraSettings& c, int width, int height);
  // The ray through film point (fx, fy), through the lens at unit-square sample `lens`, at
  // shutter time `time` in [0, 1].
  Ray generate(float fx, float fy, Vec2f lens, float time) const;
  // The film point a world point projects to through the pinhole; false behind the camera.
  bool project(const Vec3f& p, float& fx, float& fy) const;
  const Vec3f& position() const { return pos_; }
  const Vec3f& forward() const { return fwd_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  Vec3f pos_, fwd_, right_, up_;
  float tan_half_ = 1, aspect_ = 1, lens_radius_ = 0, focus_ = 1;
  int w_ = 1, h_ = 1;
};

}  // namespace wc
