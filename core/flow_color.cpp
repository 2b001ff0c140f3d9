// Middlebury flow colour coding (Baker et al. 2011, the benchmark's colour wheel): the
// direction a = atan2(−v, −u)/π ∈ [−1, 1] picks a fractional wheel position
// k = (a + 1)/2 · (55 − 1), interpolated linearly between the two nearest wheel colours;
// the radius r = |(u,v)|/max_radius blends towards white (colour = 1 − r·(1 − colour)) for
// r ≤ 1, and darkens to 75 % beyond.
#include "core/flow_color.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

using Wheel = std::array<std::array<int, 3>, kFlowWheelColours>;

Wheel make_wheel() {
  constexpr int RY = 15, YG = 6, GC = 4, CB = 11, BM = 13, MR = 6;
  static_assert(RY + YG + GC + CB + BM + MR == kFlowWheelColours);
  Wheel w{};
  int k = 0;
  for (int i = 0; i < RY; ++i) w[k++] = {255, 255 * i / RY, 0};
  for (int i = 0; i < YG; ++i) w[k++] = {255 - 255 * i / YG, 255, 0};
  for (int i = 0; i < GC; ++i) w[k++] = {0, 255, 255 * i / GC};
  for (int i = 0; i < CB; ++i) w[k++] = {0, 255 - 255 * i / CB, 255};
  for (int i = 0; i < BM; ++i) w[k++] = {255 * i / BM, 0, 255};
  for (int i = 0; i < MR; ++i) w[k++] = {255, 0, 255 - 255 * i / MR};
  return w;
}

}  // namespace

const Wheel& flow_color_wheel() {
  static const Wheel wheel = make_wheel();
  return wheel;
}

bool flow_unknown(float u, float v) {
  return !std::isfinite(u) || !std::isfinite(v) || std::abs(u) > 1e9f || std::abs(v) > 1e9f;
}

Rgb8 flow_color(float fx, float fy) {
  if (!std::isfinite(fx) || !std::isfinite(fy)) return {0, 0, 0};  // unknown: black
  const Wheel& wheel = flow_color_wheel();
  const float rad = std::sqrt(fx * fx + fy * fy);
  // + 0.0f turns −0 into +0, so flow (1, ±0) both land on colour 0 (a = −1).
  const float a = std::atan2(-(fy + 0.0f), -(fx + 0.0f)) / std::numbers::pi_v<float>;
  const float fk = (a + 1.0f) / 2.0f * float(kFlowWheelColours - 1);
  const int k0 = std::clamp(int(fk), 0, kFlowWheelColours - 1);
  const int k1 = (k0 + 1) % kFlowWheelColours;
  const float f = fk - float(k0);
  std::uint8_t out[3];
  for (int b = 0; b < 3; ++b) {
    const float c0 = float(wheel[k0][b]) / 255.0f, c1 = float(wheel[k1][b]) / 255.0f;
    float col = (1.0f - f) * c0 + f * c1;
    if (rad <= 1.0f)
      col = 1.0f - rad * (1.0f - col);  // more saturated with radius
    else
      col *= 0.75f;  // out of range
    out[b] = std::uint8_t(std::clamp(int(255.0f * col), 0, 255));
  }
  return {out[0], out[1], out[2]};
}

float max_flow_radius(const Field& u, const Field& v) {
  if (!u.same_size(v)) throw Error("flow colour: u and v fields differ in size");
  float m = 0.0f;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const float a = u.data()[i], b = v.data()[i];
    if (!flow_unknown(a, b)) m = std::max(m, std::sqrt(a * a + b * b));
  }
  return m;
}

RgbImage flow_to_color(const Field& u, const Field& v, float max_radius) {
  if (!u.same_size(v)) throw Error("flow colour: u and v fields differ in size");
  float radius = max_radius > 0.0f ? max_radius : max_flow_radius(u, v);
  if (!(radius > 0.0f)) radius = 1.0f;  // all zero: white everywhere
  const float inv = 1.0f / radius;
  RgbImage img(u.width(), u.height());
  parallel_for(0, u.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < u.width(); ++x) {
        std::uint8_t* px = img.at(x, y);
        const float a = u(x, y), b = v(x, y);
        if (flow_unknown(a, b)) {
          px[0] = px[1] = px[2] = 0;
          continue;
        }
        const Rgb8 c = flow_color(a * inv, b * inv);
        px[0] = c.r, px[1] = c.g, px[2] = c.b;
      }
  });
  return img;
}

}  // namespace wc
