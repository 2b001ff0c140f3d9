// Multi-layer optimisation (thesis Section 3.4, eqs. 3.43-3.45): the pyramid's resampling,
// the doubling of velocities from a half-resolution layer, and on real footage (the boiling
// pot) the layers lowering the error of the rebuilt heights.
#include "recon/multilayer.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "recon/normalise_heights.h"
#include "recon/preprocess.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/video_reader.h"
#include "tests/support/fields.h"

namespace wc {
namespace {

using test_support::kPi;
using test_support::make_field;

// Mass flow on heights alone, with advection: the configuration the multilayer method uses.
MassFlowParams heights_only() {
  MassFlowParams p;
  p.brightness = false;
  p.advection = true;
  return p;
}

TEST(Multilayer, HalveAndUpsampleAreCellAligned) {
  for (auto [w, h] : {std::pair{16, 12}, std::pair{17, 11}}) {
    const Field ramp = make_field(w, h, [](double x, double y) { return 0.3 * x - 0.1 * y + 2; });
    const Field half = halve(ramp);
    EXPECT_EQ(half.width(), (w + 1) / 2);
    EXPECT_EQ(half.height(), (h + 1) / 2);
    // A cell's mean is the ramp at the cell's centre (2i + 1/2, 2j + 1/2).
    EXPECT_NEAR(half(2, 3), 0.3 * 4.5 - 0.1 * 6.5 + 2, 1e-5);
    // Bilinear at the cell centres reproduces a linear function away from the border.
    const Field back = upsample(half, w, h);
    for (int y = 1; y < h - 2; ++y)
      for (int x = 1; x < w - 2; ++x) EXPECT_NEAR(back(x, y), ramp(x, y), 1e-4) << x << "," << y;
    // Exactly (bit for bit) Field::sample at (x/2 - 1/4, y/2 - 1/4), borders included.
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        ASSERT_EQ(back(x, y), half.sample(0.5f * float(x) - 0.25f, 0.5f * float(y) - 0.25f))
            << x << "," << y;
  }
  EXPECT_THROW(upsample(Field(5, 5), 12, 10), Error);
}

// The upsampling's fast row interpolation (the half-pixel pattern inside, the taps at the
// clamped ends, each coarse row interpolated once for the rows that read it) against
// Field::sample bit for bit, on random values (signed zeros among them) at every small size,
// odd and even, and the pot's levels; and the full-resolution sums built from its rows
// against the same sums of the formed upsampled field.
TEST(Multilayer, UpsampleIsSampleBitForBitAtEverySize) {
  std::uint32_t seed = 12345;
  const auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return float(int(seed >> 8) % 20001 - 10000) / 997.0f;
  };
  std::vector<std::pair<int, int>> sizes;
  for (int w = 1; w <= 9; ++w)
    for (int h = 1; h <= 9; ++h) sizes.emplace_back(w, h);
  sizes.insert(sizes.end(), {{352, 288}, {176, 144}, {88, 72}, {101, 57}});
  for (auto [w, h] : sizes) {
    Field coarse((w + 1) / 2, (h + 1) / 2);
    for (std::size_t i = 0; i < coarse.size(); ++i) coarse.data()[i] = i % 7 == 3 ? -0.0f : next();
    const Field up = upsample(coarse, w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float want = coarse.sample(0.5f * float(x) - 0.25f, 0.5f * float(y) - 0.25f);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(up(x, y)), std::bit_cast<std::uint32_t>(want))
            << w << "x" << h << " at " << x << "," << y;
      }
  }
  // Level 2 of a 352x288 pyramid into level 0, through the rows, against the formed fields.
  const std::vector<std::pair<int, int>> pyr{{352, 288}, {176, 144}, {88, 72}};
  Field l2(88, 72), a(352, 288), sfs(352, 288);
  for (std::size_t i = 0; i < l2.size(); ++i) l2.data()[i] = next();
  for (std::size_t i = 0; i < a.size(); ++i) a.data()[i] = next(), sfs.data()[i] = next();
  const Field full = upsample(upsample(l2, 176, 144), 352, 288);
  Field scaled = a, want = a;
  add_scaled_full(scaled, 0.75f, l2, 3.0f, 2, pyr);
  for (std::size_t i = 0; i < want.size(); ++i)
    want.data()[i] = 0.75f * want.data()[i] + 3.0f * full.data()[i];
  for (std::size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint32_t>(scaled.data()[i]),
              std::bit_cast<std::uint32_t>(want.data()[i]))
        << i;
  Field sum = a, sum_want = a;
  const double ed = add_full_and_error(sfs, sum, l2, 2, pyr);
  for (std::size_t i = 0; i < sum_want.size(); ++i)
    sum_want.data()[i] = sum_want.data()[i] + 1.0f * full.data()[i];
  EXPECT_EQ(ed, height_error(sfs, sum_want));
  for (std::size_t i = 0; i < sum.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint32_t>(sum.data()[i]),
              std::bit_cast<std::uint32_t>(sum_want.data()[i]))
        << i;
}

// The same smooth standing wave reconstructed at full and at half resolution: the half-
// resolution velocity, in its own pixels per frame, is half the full-resolution one, so
// bringing it up doubles it.
TEST(Multilayer, HalfResolutionVelocitiesDouble) {
  const int n = 96;
  const double k = 2 * kPi / n;
  auto wave = [&](double t) {
    return make_field(n, n, [&](double x, double y) {
      return 0.04 * std::cos(0.4 * t) * std::cos(k * (x + 0.5)) * std::cos(k * (y + 0.5));
    });
  };
  MassFlowParams p = heights_only();
  p.epsilon = 1e-5f;
  const std::vector<Field> full{wave(1), wave(2)};
  const std::vector<Field> half{halve(full[0]), halve(full[1])};
  const LayerFlow lf = solve_layer(full, {}, p), lh = solve_layer(half, {}, p);
  const Field up_u = upsample(lh.u[0], n, n), up_v = upsample(lh.v[0], n, n);
  double diff = 0, norm = 0, diff_unscaled = 0;
  for (int y = 12; y < n - 12; ++y)
    for (int x = 12; x < n - 12; ++x) {
      diff +=
          std::pow(2 * up_u(x, y) - lf.u[0](x, y), 2) + std::pow(2 * up_v(x, y) - lf.v[0](x, y), 2);
      diff_unscaled +=
          std::pow(up_u(x, y) - lf.u[0](x, y), 2) + std::pow(up_v(x, y) - lf.v[0](x, y), 2);
      norm += std::pow(lf.u[0](x, y), 2) + std::pow(lf.v[0](x, y), 2);
    }
  const double rel = std::sqrt(diff / norm), rel_unscaled = std::sqrt(diff_unscaled / norm);
  std::printf(
      "[wave 96x96 vs 48x48] |2 up(u_half) - u_full| / |u_full| = %.4f (without the "
      "factor 2: %.4f)\n",
      rel, rel_unscaled);
  EXPECT_LT(rel, 0.05);
  EXPECT_GT(rel_unscaled, 0.4);
}

// Boiling pot, frames 1-8, 120x80 at 120,80, SFS normalised as the recon pipeline does.
std::vector<Field> pot_heights(int frames) {
  VideoReader reader(WATERCAST_SHARED_DATA "/video/boiling_pot_352x288.avi");
  std::vector<Field> h;
  Field lum;
  while (int(h.size()) < frames && reader.read(lum))
    h.push_back(sfs_tsai_shah(gaussian_lowpass(crop(lum, {120, 80, 120, 80}), 1.0f), SfsParams{}));
  const HeightRange r = robust_range(h);
  for (Field& f : h) {
    rescale_to_unit(f, r);
    remove_frame_mean(f);
  }
  return h;
}

TEST(Multilayer, ResidualLayersLowerTheErrorOnRealFootage) {
  const std::vector<Field> sfs = pot_heights(8);
  const MassFlowParams p = heights_only();
  const LayerFlow single = solve_layer(sfs, {}, p);
  double single_ed = 0;
  for (std::size_t t = 1; t < sfs.size(); ++t) single_ed += height_error(sfs[t], single.rebuilt[t]);
  single_ed /= double(sfs.size() - 1);
  const MultilayerResult m = multilayer_flow(sfs, p);
  std::printf(
      "[boiling pot 120x80, 8 frames] one layer: mean ED %.4f; multilayer: %d layers, "
      "mean ED after each layer tried:",
      single_ed, m.layers);
  for (double r : m.residual) std::printf(" %.4f", r);
  std::printf("\n");
  ASSERT_GE(m.layers, 2);
  EXPECT_NEAR(m.residual[0], single_ed, 1e-9);  // layer 0 is the single-layer method
  for (int i = 1; i < m.layers; ++i) {
    EXPECT_LT(m.residual[std::size_t(i)], m.residual[std::size_t(i - 1)]);
  }
  if (int(m.residual.size()) > m.layers) {  // the layer that stopped the pyramid did not help
    EXPECT_GE(m.residual.back(), m.residual[std::size_t(m.layers - 1)]);
  }
  EXPECT_LT(m.residual[std::size_t(m.layers - 1)], 0.9 * single_ed);
  ASSERT_EQ(m.height.size(), sfs.size());
  ASSERT_EQ(m.u.size(), sfs.size() - 1);
  EXPECT_LT(height_error(sfs[0], m.height[0]), 1e-6);  // frame 1 is the SFS frame
}

TEST(Multilayer, TransportVelocityIsTheWeightedMeanOfTheLayers) {
  // Two layers: Sum stores U0 + X1 (X1 = 2 up(u1), eqs. 3.44-3.45), Transport the weighted mean
  // (U0 + X1/16) / (1 + 1/16) (multilayer.h); both store the same heights (eq. 3.43).
  const std::vector<Field> sfs = pot_heights(6);
  const MassFlowParams p = heights_only();
  const LayerFlow single = solve_layer(sfs, {}, p);
  MultilayerParams ml;
  ml.max_layers = 2;
  ml.velocity = LayerVelocity::Sum;
  const MultilayerResult sum = multilayer_flow(sfs, p, ml);
  ml.velocity = LayerVelocity::Transport;
  const MultilayerResult tr = multilayer_flow(sfs, p, ml);
  ASSERT_EQ(sum.layers, 2);
  ASSERT_EQ(tr.layers, 2);
  for (std::size_t t = 0; t < sfs.size(); ++t)
    for (std::size_t i = 0; i < sfs[t].size(); ++i)
      ASSERT_EQ(sum.height[t].data()[i], tr.height[t].data()[i]) << t << " " << i;
  double max_diff = 0, mean_x1 = 0, mean_u0 = 0;
  for (std::size_t t = 0; t + 1 < sfs.size(); ++t)
    for (std::size_t i = 0; i < sfs[t].size(); ++i) {
      const double u0 = single.u[t].data()[i], x1 = sum.u[t].data()[i] - u0;
      const double want = (u0 + x1 / 16) / (1 + 1.0 / 16);
      max_diff = std::max(max_diff, std::abs(tr.u[t].data()[i] - want));
      mean_x1 += std::abs(x1), mean_u0 += std::abs(u0);
    }
  EXPECT_LT(max_diff, 1e-5);
  // The residual layer's velocity is of the order of the water's, so the sum is far off.
  EXPECT_GT(mean_x1, 0.2 * mean_u0);
  // The weights' premise: the data part of a pixel's Hessian, β²(a² + b²) with a = Dx h / d,
  // b = Dy h / d, is about 1 % of its smoothness part α² + 2β² (energy discretisation, γ = 2)
  // or less: on the pot's SFS heights 1.04 % in the worst frame, on the first residual level
  // 0.12 %. Asserted < 2 %.
  const auto data_part = [&](const Field& h) {
    const Field dx = central_dx(h), dy = central_dy(h);
    double s = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double d = std::max(p.base_depth + h.data()[i], p.min_depth);
      s += (double(dx.data()[i]) * dx.data()[i] + double(dy.data()[i]) * dy.data()[i]) / (d * d);
    }
    return double(p.beta) * p.beta * s / double(h.size());
  };
  const double smooth = double(p.alpha) * p.alpha + 2.0 * p.beta * p.beta;
  double worst0 = 0, worst1 = 0;
  for (std::size_t t = 0; t < sfs.size(); ++t) {
    Field r = sfs[t];
    for (std::size_t i = 0; i < r.size(); ++i) r.data()[i] -= single.rebuilt[t].data()[i];
    worst0 = std::max(worst0, data_part(sfs[t]) / smooth);
    worst1 = std::max(worst1, data_part(halve(r)) / smooth);
  }
  std::printf(
      "data part / smoothness part of the Hessian: SFS heights %.2e, residual level 1 %.2e\n",
      worst0, worst1);
  EXPECT_LT(worst0, 0.02);
  EXPECT_LT(worst1, 0.02);
}

}  // namespace
}  // namespace wc
