// Synthetic water clips with known motion (recon/synthetic_water.h, issue 13).
//   h0(x) = Σ_k A_k cos(k_k · x + φ_k): directions uniform, wavelengths uniform in
//   [min, max], phases uniform, the amplitudes equal in slope (A_k |k_k| the same for every k)
//   and scaled so the RMS slope of h0 is rms_slope (the mean of |∇h0|² is Σ (A_k |k_k|)² / 2).
//   Translation: X(x, t) = x - t (u, v). Rotation about the frame's centre c with angular speed
//   ω = edge_speed / (min(w, h) / 2): X(x, t) = c + Rot(-ω t)(x - c). Both are divergence-free
//   and steady; the displacement from t to t+1 is (u, v), resp. Rot(ω)(x - c) - (x - c).
//   Brightness: R(p, q) of method.md with ps = qs = 0 and (p, q) = ∇h (the analytic gradient:
//   |∇h| is invariant under the rotation, so the image moves exactly with the water).
#include "recon/synthetic_water.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/error.h"
#include "core/media.h"

namespace wc {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

SyntheticWater::SyntheticWater(const SyntheticClipParams& p) : p_(p) {
  if (p.width < 8 || p.height < 8 || p.frames < 2 || p.waves < 1 || !(p.min_wavelength > 2) ||
      !(p.max_wavelength >= p.min_wavelength) || !(p.rms_slope > 0))
    throw Error("synthetic water: bad parameters");
  std::mt19937 rng(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double slope_each = p.rms_slope * std::sqrt(2.0 / double(p.waves));
  for (int k = 0; k < p.waves; ++k) {
    const double dir = 2 * kPi * unit(rng);
    const double lambda = p.min_wavelength + (p.max_wavelength - p.min_wavelength) * unit(rng);
    const double kk = 2 * kPi / lambda;
    waves_.push_back(
        {kk * std::cos(dir), kk * std::sin(dir), slope_each / kk, 2 * kPi * unit(rng)});
  }
  cx_ = 0.5 * (p.width - 1);
  cy_ = 0.5 * (p.height - 1);
  omega_ = p.edge_speed / (0.5 * std::min(p.width, p.height));
}

void SyntheticWater::origin(double x, double y, int t, double& x0, double& y0) const {
  if (p_.motion == SyntheticMotionKind::Translation) {
    x0 = x - t * p_.u;
    y0 = y - t * p_.v;
    return;
  }
  const double a = -omega_ * t, c = std::cos(a), s = std::sin(a);
  const double dx = x - cx_, dy = y - cy_;
  x0 = cx_ + c * dx - s * dy;
  y0 = cy_ + s * dx + c * dy;
}

double SyntheticWater::height(double x, double y, int t) const {
  double x0, y0;
  origin(x, y, t, x0, y0);
  double h = 0;
  for (const Wave& w : waves_) h += w.amplitude * std::cos(w.kx * x0 + w.ky * y0 + w.phase);
  return h;
}

void SyntheticWater::gradient(double x, double y, int t, double& hx, double& hy) const {
  double x0, y0;
  origin(x, y, t, x0, y0);
  double gx = 0, gy = 0;  // ∇h0 at the origin
  for (const Wave& w : waves_) {
    const double s = -w.amplitude * std::sin(w.kx * x0 + w.ky * y0 + w.phase);
    gx += s * w.kx;
    gy += s * w.ky;
  }
  if (p_.motion == SyntheticMotionKind::Translation) {
    hx = gx, hy = gy;
    return;
  }
  // h(x) = h0(c + Q (x - c)), Q = Rot(-ωt): ∇h = Qᵀ ∇h0.
  const double a = -omega_ * t, c = std::cos(a), s = std::sin(a);
  hx = c * gx + s * gy;
  hy = -s * gx + c * gy;
}

Field SyntheticWater::brightness(int t) const {
  Field e(p_.width, p_.height);
  for (int y = 0; y < p_.height; ++y)
    for (int x = 0; x < p_.width; ++x) {
      double hx, hy;
      gradient(x, y, t, hx, hy);
      e(x, y) = float(1.0 / std::sqrt(1.0 + hx * hx + hy * hy));
    }
  return e;
}

std::vector<std::uint8_t> SyntheticWater::frame_bytes(int t) const {
  const Field e = brightness(t);
  std::vector<std::uint8_t> b(e.size());
  for (std::size_t i = 0; i < e.size(); ++i)
    b[i] = std::uint8_t(std::clamp(std::lround(255.0 * double(e.data()[i])), 0L, 255L));
  return b;
}

void SyntheticWater::true_velocity(double x, double y, double& u, double& v) const {
  if (p_.motion == SyntheticMotionKind::Translation) {
    u = p_.u, v = p_.v;
    return;
  }
  const double c = std::cos(omega_), s = std::sin(omega_);
  const double dx = x - cx_, dy = y - cy_;
  u = c * dx - s * dy - dx;
  v = s * dx + c * dy - dy;
}

void write_synthetic_video(const SyntheticWater& water, const std::filesystem::path& path) {
  const SyntheticClipParams& p = water.params();
  const auto out =
      media::module("to write videos").create_ffv1_video(path.string(), p.width, p.height, 25.0);
  if (!out) throw Error(path.string() + ": OpenCV cannot write an FFV1 video here");
  for (int t = 0; t < p.frames; ++t) out->write_grey(water.frame_bytes(t).data());
  out->close();
}

VelocityAccuracy velocity_accuracy(const SyntheticWater& water, const std::vector<Field>& u,
                                   const std::vector<Field>& v, int margin) {
  const SyntheticClipParams& p = water.params();
  if (u.size() + 1 < std::size_t(p.frames) || v.size() < u.size())
    throw Error("velocity accuracy: " + std::to_string(u.size()) +
                " velocity frames for a clip of " + std::to_string(p.frames));
  double err = 0, speed = 0, truth = 0, n = 0;
  for (int t = 0; t + 1 < p.frames; ++t) {
    const Field &fu = u[std::size_t(t)], &fv = v[std::size_t(t)];
    if (fu.width() != p.width || fu.height() != p.height || !fv.same_size(fu))
      throw Error("velocity accuracy: frame " + std::to_string(t + 1) + " has the wrong size");
    for (int y = margin; y < p.height - margin; ++y)
      for (int x = margin; x < p.width - margin; ++x) {
        double tu, tv;
        water.true_velocity(x, y, tu, tv);
        const double a = fu(x, y), b = fv(x, y);
        err += std::hypot(a - tu, b - tv);
        speed += std::hypot(a, b);
        truth += std::hypot(tu, tv);
        n += 1;
      }
  }
  if (n == 0) throw Error("velocity accuracy: the margin leaves no pixel");
  VelocityAccuracy r;
  r.aepe = err / n;
  r.mean_speed = speed / n;
  r.true_speed = truth / n;
  r.speed_ratio = r.mean_speed / r.true_speed;
  return r;
}

}  // namespace wc
