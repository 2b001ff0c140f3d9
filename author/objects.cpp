// Floating and anchored objects (thesis Sections 4.4 and 4.6, eqs. 4.11–4.20; objects.h).
#include "author/objects.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace wc {

namespace {

// Bilinear interpolation of per-sample vectors (columns wrap on closed grids).
template <typename F>  // a std::vector or a BaseField (author/base_field.h)
Vec3d bilinear(const F& f, int W, int H, bool wrap, Vec2d p) {
  double x = p.x, y = std::clamp(p.y, 0.0, double(H - 1));
  int x0, x1;
  if (wrap) {
    x -= W * std::floor(x / W);
    x0 = std::min(int(x), W - 1), x1 = (x0 + 1) % W;
  } else {
    x = std::clamp(x, 0.0, double(W - 1));
    x0 = std::min(int(x), W - 2), x1 = x0 + 1;
  }
  const int y0 = std::min(int(y), H - 2), y1 = y0 + 1;
  const double a = x - x0, b = y - y0;
  auto at = [&](int i, int j) { return Vec3d(f[std::size_t(j) * W + i]); };
  return (at(x0, y0) * (1 - a) + at(x1, y0) * a) * (1 - b) +
         (at(x0, y1) * (1 - a) + at(x1, y1) * a) * b;
}

}  // namespace

Vec2d grid_position_of(const ShapedGrid& rest, Vec3d world, bool& ok) {
  const int W = rest.width, H = rest.height;
  double best = std::numeric_limits<double>::max();
  Vec2d p{0, 0};
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const double d = length(Vec3d(rest.position[std::size_t(j) * W + i]) - world);
      if (d < best) best = d, p = {double(i), double(j)};
    }
  // Gauss–Newton on the bilinear surface P(x, y) (eq. 4.20) towards the point.
  for (int it = 0; it < 20; ++it) {
    const double h = 0.25;
    const Vec3d P = map_to_surface(rest, p.x, p.y);
    const Vec3d Px =
        (map_to_surface(rest, p.x + h, p.y) - map_to_surface(rest, p.x - h, p.y)) / (2 * h);
    const Vec3d Py =
        (map_to_surface(rest, p.x, p.y + h) - map_to_surface(rest, p.x, p.y - h)) / (2 * h);
    const Vec3d r = world - P;
    const double a = dot(Px, Px), b = dot(Px, Py), c = dot(Py, Py);
    const double det = a * c - b * b;
    if (std::fabs(det) < 1e-20) break;
    const double gx = dot(Px, r), gy = dot(Py, r);
    const double dx = (c * gx - b * gy) / det, dy = (a * gy - b * gx) / det;
    p.x += std::clamp(dx, -2.0, 2.0);
    p.y += std::clamp(dy, -2.0, 2.0);
    p.y = std::clamp(p.y, 0.0, double(H - 1));
    if (!rest.wrap_x) p.x = std::clamp(p.x, 0.0, double(W - 1));
    if (std::fabs(dx) + std::fabs(dy) < 1e-9) break;
  }
  if (rest.wrap_x) p.x -= W * std::floor(p.x / W);
  // On the surface: the remaining offset lies along the normal, not in the surface.
  const Vec3d P = map_to_surface(rest, p.x, p.y);
  const Vec3d n = surface_normal_at(rest, p.x, p.y);
  const Vec3d r = world - P;
  const Vec3d in_plane = r - n * dot(r, n);
  const Vec3d cell = map_to_surface(rest, std::min(p.x + 1, W - 1.0), p.y) - P;
  ok = length(in_plane) <= 1e-3 + 0.01 * std::max(length(cell), 1e-9);
  return p;
}

void spring_from_response(double response, double fps, double& natural_frequency_hz,
                          double& damping_ratio) {
  // b += r (b* - b) each frame is the lag db/dt = (b* - b)/tau with exp(-dt/tau) = 1 - r; a
  // critically damped spring with omega = 1/tau has the same time constant. r = 1 (no lag)
  // is capped at tau = a tenth of a frame.
  const double keep = std::max(1.0 - response, 1e-6);
  const double tau = std::max(1.0 / (fps * -std::log(keep)), 0.1 / fps);
  natural_frequency_hz = 1.0 / (2 * M_PI * tau);
  damping_ratio = 1.0;
}

namespace {

// The damped spring b'' = w^2 (b* - b) - 2 z w b' over dt seconds, the target moving linearly
// from b0 to b1 over the step; RK4 in sub-steps of at most 0.05/w seconds, so the result is
// the spring's motion (independent of the frame rate) to far below a degree.
void spring_step(Vec3d& b, Vec3d& r, const Vec3d& b0, const Vec3d& b1, double dt, double w,
                 double z) {
  const int n = std::max(1, int(std::ceil(dt * w / 0.05)));
  const double h = dt / n;
  auto acc = [&](const Vec3d& p, const Vec3d& q, double tau) {
    const Vec3d target = b0 + (b1 - b0) * (tau / dt);
    return (target - p) * (w * w) - q * (2 * z * w);
  };
  for (int k = 0; k < n; ++k) {
    const double t0 = k * h;
    const Vec3d k1b = r, k1r = acc(b, r, t0);
    const Vec3d k2b = r + k1r * (h / 2), k2r = acc(b + k1b * (h / 2), k2b, t0 + h / 2);
    const Vec3d k3b = r + k2r * (h / 2), k3r = acc(b + k2b * (h / 2), k3b, t0 + h / 2);
    const Vec3d k4b = r + k3r * h, k4r = acc(b + k3b * h, k4b, t0 + h);
    b += (k1b + k2b * 2.0 + k3b * 2.0 + k4b) * (h / 6);
    r += (k1r + k2r * 2.0 + k3r * 2.0 + k4r) * (h / 6);
  }
}

}  // namespace

ObjectSimulator::ObjectSimulator(std::vector<ObjectSpec> specs, const BaseGrid& base,
                                 const ShapeSettings& shape, const std::string& what,
                                 const std::vector<std::size_t>& numbers)
    : specs_(std::move(specs)), base_(base), shape_(shape), motion_(grid_motion_of(base)) {
  if (!specs_.empty()) {  // the surface at rest (no objects: nothing reads it)
    const Field zero(base.width, base.height, 0.0f);
    shape_frame(base, zero, zero, zero, zero, shape_, rest_);
  }
  pos_.resize(specs_.size());
  bend_.assign(specs_.size(), Vec3d{0, 0, 0});
  bend_rate_.assign(specs_.size(), Vec3d{0, 0, 0});
  bend_target_.assign(specs_.size(), Vec3d{0, 0, 0});
  flow_.assign(specs_.size(), Vec3d{0, 0, 0});
  yaw_.assign(specs_.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    ObjectSpec& sp = specs_[k];
    if (sp.kind == ObjectKind::Anchored && sp.response > 0)
      spring_from_response(sp.response, shape_.fps, sp.natural_frequency_hz, sp.damping_ratio);
    const ObjectSpec& s = specs_[k];
    const std::size_t number = k < numbers.size() ? numbers[k] : k;
    if (s.in_world) {
      bool ok = false;
      pos_[k] = grid_position_of(rest_, s.world, ok);
      if (!ok)
        throw Error(what + "[" + std::to_string(number) + "]." +
                    (s.kind == ObjectKind::Floating ? "start_world" : "root_world") +
                    ": the point is not on the water surface");
    } else {
      pos_[k] = s.grid;
      if (s.grid.x < 0 || s.grid.y < 0 || s.grid.x > base.width - 1 || s.grid.y > base.height - 1)
        throw Error(what + "[" + std::to_string(number) + "]." +
                    (s.kind == ObjectKind::Floating ? "start" : "root") + ": (" +
                    std::to_string(s.grid.x) + ", " + std::to_string(s.grid.y) +
                    ") is outside the " + size_text(base.width, base.height) + " grid");
    }
  }
}

Vec3d ObjectSimulator::world_velocity(const Field& u, const Field& v, Vec2d p) const {
  const Vec2d vel = velocity_at(motion_, u, v, p, {0, 0});
  const Vec3d du = bilinear(base_.du, base_.width, base_.height, base_.wrap_x, p);
  const Vec3d dv = bilinear(base_.dv, base_.width, base_.height, base_.wrap_x, p);
  const Vec3d local = (du * vel.x + dv * vel.y) * (shape_.fps * shape_.placement.scale);
  return shape_.placement.rotation() * local;
}

void ObjectSimulator::update_bend(const Field& u, const Field& v) {
  const Vec3d up = rest_.up;
  const double dt = 1.0 / shape_.fps;
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const ObjectSpec& s = specs_[k];
    if (s.kind != ObjectKind::Floating || s.heading != Heading::Flow) continue;
    const Vec3d w = world_velocity(u, v, pos_[k]);
    const Vec3d wh = w - up * dot(w, up);
    // Exponential smoothing in seconds, then the turn-rate limit.
    const double a =
        first_bend_ || s.heading_smoothing_s <= 0 ? 1.0 : 1 - std::exp(-dt / s.heading_smoothing_s);
    flow_[k] = flow_[k] + (wh - flow_[k]) * a;
    const Vec3d f = quat_rotate(quat_from_to(up, {0, 0, 1}), flow_[k]);  // in the xy plane
    if (std::hypot(f.x, f.y) <= 1e-9) continue;
    const double target = std::atan2(f.y, f.x);
    if (std::isnan(yaw_[k])) {
      yaw_[k] = target;
      continue;
    }
    const double turn = std::remainder(target - yaw_[k], 2 * M_PI);
    const double most = s.max_turn_rate_deg * M_PI / 180 * dt;
    yaw_[k] = std::remainder(yaw_[k] + std::clamp(turn, -most, most), 2 * M_PI);
  }
  first_bend_ = false;
  update_springs(u, v);
}

void ObjectSimulator::update_springs(const Field& u, const Field& v) {
  const Vec3d up = rest_.up;
  const double dt = 1.0 / shape_.fps;
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const ObjectSpec& s = specs_[k];
    if (s.kind == ObjectKind::Floating) continue;
    const Vec3d w = world_velocity(u, v, pos_[k]);
    const Vec3d wh = w - up * dot(w, up);
    const double speed = length(wh);
    const double angle = s.max_bend_deg * M_PI / 180 * std::tanh(speed / s.speed_ref);
    const Vec3d target = speed > 1e-12 ? wh * (angle / speed) : Vec3d{0, 0, 0};
    if (first_spring_) {
      bend_[k] = target;  // at rest in the first frame's flow
    } else {
      spring_step(bend_[k], bend_rate_[k], bend_target_[k], target, dt,
                  2 * M_PI * s.natural_frequency_hz, s.damping_ratio);
      bend_[k] = bend_[k] - up * dot(bend_[k], up);  // stays horizontal
    }
    bend_target_[k] = target;
  }
  first_spring_ = false;
}

bool ObjectSimulator::has_anchored() const {
  for (const ObjectSpec& s : specs_)
    if (s.kind == ObjectKind::Anchored) return true;
  return false;
}

bool ObjectSimulator::has_floating() const {
  for (const ObjectSpec& s : specs_)
    if (s.kind == ObjectKind::Floating) return true;
  return false;
}

std::vector<ObjectPose> ObjectSimulator::poses(const ShapedGrid& g) const {
  return poses_on(g, nullptr);
}

std::vector<ObjectPose> ObjectSimulator::poses(const ShapedGrid& g, const Mesh& written) const {
  if (!locator_ || locator_->triangle_count() != written.triangles.size())
    locator_ = std::make_unique<SurfaceLocator>(written, g.width, g.height, g.wrap_x);
  return poses_on(g, &written);
}

std::vector<ObjectPose> ObjectSimulator::poses_on(const ShapedGrid& g, const Mesh* written) const {
  std::vector<ObjectPose> out(specs_.size());
  const Vec3d z{0, 0, 1};
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const ObjectSpec& s = specs_[k];
    ObjectPose& o = out[k];
    o.grid = pos_[k];
    double yaw = s.yaw_deg * M_PI / 180;
    if (s.kind == ObjectKind::Floating) {
      // Eq. 4.20: the grid position on the shaped surface (on the written mesh when given);
      // tilted with its normal.
      const MeshPoint mp = written ? locator_->locate(*written, pos_[k].x, pos_[k].y) : MeshPoint{};
      Vec3d n, p;
      if (mp.triangle >= 0) {
        n = normalize(interpolate(written->normal, *written, mp), g.up);
        p = interpolate(written->position, *written, mp);
      } else {
        n = surface_normal_at(g, pos_[k].x, pos_[k].y);
        p = map_to_surface(g, pos_[k].x, pos_[k].y);
      }
      o.position = p + n * s.offset;
      if (s.heading == Heading::Flow && !std::isnan(yaw_[k])) yaw += yaw_[k];
      o.rotation = quat_mul(quat_from_to(z, n), quat_axis_angle(z, yaw));
    } else {
      o.position = map_to_surface(rest_, pos_[k].x, pos_[k].y);
      const Vec3d b = bend_[k];
      const double angle = length(b);
      Quat tilt;
      if (angle > 1e-12) tilt = quat_axis_angle(normalize(cross(rest_.up, b / angle)), angle);
      o.rotation = quat_mul(quat_mul(tilt, quat_from_to(z, rest_.up)), quat_axis_angle(z, yaw));
      o.bend_deg = angle * 180 / M_PI;
      o.tip = o.position + quat_rotate(o.rotation, z * (s.length * s.scale));
    }
  }
  return out;
}

void ObjectSimulator::advance(const Field& u, const Field& v) {
  for (std::size_t k = 0; k < specs_.size(); ++k)
    if (specs_[k].kind == ObjectKind::Floating)
      pos_[k] = advect_step(motion_, u, v, pos_[k], {0, 0});  // eqs. 4.11–4.19
}

namespace {
Json vec(const Vec3d& v) {
  return Json::array({v.x, v.y, v.z});
}
}  // namespace

void ObjectTrack::add(int frame, const std::vector<ObjectPose>& poses) {
  for (std::size_t k = 0; k < specs_.size() && k < poses.size(); ++k) {
    const ObjectPose& p = poses[k];
    Json r = {{"frame", frame},
              {"position", vec(p.position)},
              {"rotation", Json::array({p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z})},
              {"grid", Json::array({p.grid.x, p.grid.y})}};
    if (specs_[k].kind == ObjectKind::Anchored) {
      r["tip"] = vec(p.tip);
      r["bend"] = p.bend_deg;
    }
    frames_[k].push_back(std::move(r));
  }
}

Json ObjectTrack::to_json(double fps, int first, int last) const {
  Json objs = Json::array();
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const ObjectSpec& s = specs_[k];
    Json o = {{"name", s.name},
              {"type", s.kind == ObjectKind::Floating ? "floating" : "anchored"},
              {"model", s.model.string()},
              {"scale", s.scale}};
    if (s.kind == ObjectKind::Anchored) o["length"] = s.length;
    o["frames"] = frames_[k].is_null() ? Json::array() : frames_[k];
    objs.push_back(std::move(o));
  }
  return {{"format", "watercast-objects"},
          {"version", 1},
          {"fps", fps},
          {"frames", Json::array({first, last})},
          {"axes",
           "world z up; rotation is a unit quaternion [w, x, y, z] turning the model's "
           "axes (+z up, +x forward) into the world; position is the model's origin"},
          {"objects", objs}};
}

}  // namespace wc
