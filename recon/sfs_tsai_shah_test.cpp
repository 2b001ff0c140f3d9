// Tsai–Shah SFS (thesis Appendix A): hand-computed update steps, and the recovered depth of
// the synthetic Mozart bust (Zhang, Tsai, Cryer & Shah 1999) against its true depth.
#include "recon/sfs_tsai_shah.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/exr_io.h"
#include "core/image_io.h"

namespace wc {
namespace {

// The update of method.md written out for one pixel, in double, independent of the code.
struct HandPixel {
  double z, s;
};
HandPixel hand_update(double p, double q, double e, double ps, double qs, double z, double s) {
  const double norm_s = std::sqrt(1 + ps * ps + qs * qs);
  const double norm = std::sqrt(1 + p * p + q * q);
  const double r = std::max(0.0, (1 + p * ps + q * qs) / (norm * norm_s));
  const double f = e - r;
  const double dfdz =
      -((ps + qs) / (norm * norm_s) -
        (p + q) * (1 + p * ps + q * qs) / (std::pow(1 + p * p + q * q, 1.5) * norm_s));
  const double k = s * dfdz / (1e-8 + s * dfdz * dfdz);
  return {z + k * (-f), (1 - k * dfdz) * s};
}

const double kImg[3][3] = {{0.2, 0.5, 0.9}, {0.4, 0.7, 0.3}, {0.6, 0.1, 0.8}};  // [y][x]

Field small_image() {
  Field e(3, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) e(x, y) = float(kImg[y][x]);
  return e;
}

TEST(SfsTsaiShah, FirstIterationByHand) {
  const double ps = 0.3 / 0.9, qs = -0.2 / 0.9;
  const Field z = sfs_tsai_shah(small_image(), {1, 0.3f, -0.2f, 0.9f});
  // Iteration 1 reads Z = 0 everywhere, so p = q = 0 at every pixel: R = 1/|(ps,qs,1)|,
  // df/dZ = −(ps+qs)/|(ps,qs,1)|, and Z¹ = −K·(E − R).
  const double norm_s = std::sqrt(1 + ps * ps + qs * qs);
  const double r = 1 / norm_s, dfdz = -(ps + qs) / norm_s;
  const double k = 0.01 * dfdz / (1e-8 + 0.01 * dfdz * dfdz);
  const double interior = -k * (kImg[1][1] - r);   // pixel (1,1)
  const double first_row = -k * (kImg[0][2] - r);  // pixel (2,0)
  EXPECT_NEAR(z(1, 1), interior, 1e-5 * std::abs(interior));
  EXPECT_NEAR(z(2, 0), first_row, 1e-5 * std::abs(first_row));
  // The same through the generic hand update.
  EXPECT_NEAR(z(0, 2), hand_update(0, 0, kImg[2][0], ps, qs, 0, 0.01).z, 1e-5);
}

TEST(SfsTsaiShah, SecondIterationByHandWithNonZeroGradient) {
  const double ps = 0.3 / 0.9, qs = -0.2 / 0.9;
  // Iteration 1 by hand at every pixel.
  HandPixel it1[3][3];
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) it1[y][x] = hand_update(0, 0, kImg[y][x], ps, qs, 0, 0.01);
  // Iteration 2 at the interior pixel (1,1) and at (2,2): p, q from iterate 1 (Jacobi).
  for (auto [x, y] : {std::pair{1, 1}, std::pair{2, 2}}) {
    const double p = it1[y][x].z - it1[y][x - 1].z, q = it1[y][x].z - it1[y - 1][x].z;
    ASSERT_GT(std::abs(p), 0.1);
    ASSERT_GT(std::abs(q), 0.1);
    const HandPixel want = hand_update(p, q, kImg[y][x], ps, qs, it1[y][x].z, it1[y][x].s);
    const Field z = sfs_tsai_shah(small_image(), {2, 0.3f, -0.2f, 0.9f});
    EXPECT_NEAR(z(x, y), want.z, 1e-4 * std::max(1.0, std::abs(want.z))) << x << "," << y;
  }
  // First row and first column keep p = q = 0 at iteration 2.
  const HandPixel want = hand_update(0, 0, kImg[0][1], ps, qs, it1[0][1].z, it1[0][1].s);
  const Field z = sfs_tsai_shah(small_image(), {2, 0.3f, -0.2f, 0.9f});
  EXPECT_NEAR(z(1, 0), want.z, 1e-4 * std::max(1.0, std::abs(want.z)));
}

TEST(SfsTsaiShah, WholeImageMatchesHandSweepInJacobiOrder) {
  // A 13×6 image (wide enough for the 4-pixel vector path and its scalar tail), 3 sweeps by
  // hand in double, each reading only the previous sweep.
  const int w = 13, h = 6;
  Field e(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) e(x, y) = float(0.5 + 0.45 * std::sin(0.9 * x + 1.7 * y));
  const double ps = -0.25 / 0.97, qs = 0.1 / 0.97;
  std::vector<HandPixel> cur(std::size_t(w * h), HandPixel{0, 0.01}), next = cur;
  for (int it = 0; it < 3; ++it) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const auto at = [&](int i, int j) { return cur[std::size_t(j * w + i)]; };
        const bool edge = x == 0 || y == 0;
        const double p = edge ? 0 : at(x, y).z - at(x - 1, y).z;
        const double q = edge ? 0 : at(x, y).z - at(x, y - 1).z;
        next[std::size_t(y * w + x)] = hand_update(p, q, e(x, y), ps, qs, at(x, y).z, at(x, y).s);
      }
    cur = next;
  }
  const Field z = sfs_tsai_shah(e, {3, -0.25f, 0.1f, 0.97f});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double want = cur[std::size_t(y * w + x)].z;
      ASSERT_NEAR(z(x, y), want, 2e-4 * std::max(1.0, std::abs(want))) << x << "," << y;
    }
}

TEST(SfsTsaiShah, FrontalLightIsNudged) {
  // With Sx = Sy = 0 the update uses Sx = Sy = 0.01, so the depth moves.
  const Field z = sfs_tsai_shah(small_image(), {1, 0.0f, 0.0f, 1.0f});
  const HandPixel want = hand_update(0, 0, kImg[1][1], 0.01, 0.01, 0, 0.01);
  EXPECT_NEAR(z(1, 1), want.z, 1e-4 * std::abs(want.z));
  EXPECT_GT(std::abs(z(1, 1)), 1.0f);
  const SfsLight l = sfs_light({1, 0.0f, 0.0f, 2.0f});
  EXPECT_FLOAT_EQ(l.ps, 0.005f);
  EXPECT_FLOAT_EQ(l.qs, 0.005f);
}

TEST(SfsTsaiShah, VectorLanesEqualTheScalarUpdateBitForBit) {
  // One sweep over a 53-pixel-wide image (16-, 8- or 4-float vectors and a scalar tail),
  // random brightness, iterate and variance, steep enough that some reflectances clamp at 0.
  // Each interior pixel is then swept alone: a 2x2 image whose (1,1) holds it and its two
  // neighbours, which only the scalar update reaches. The same bits, pixel by pixel.
  const SfsLight l = sfs_light({1, -0.6f, 0.4f, 0.8f});
  const int w = 53, h = 5;
  Field e(w, h), z0(w, h), z1(w, h), s(w, h);
  unsigned seed = 12345;
  const auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return float(seed >> 8) / float(1u << 24);
  };
  for (std::size_t i = 0; i < e.size(); ++i) {
    e.data()[i] = next();
    z0.data()[i] = 6.0f * next() - 3.0f;
    s.data()[i] = 0.001f + 0.02f * next();
  }
  const Field s0 = s;
  sfs_iterate(e, l, z0, z1, s);
  int clamped = 0;
  for (int y = 1; y < h; ++y)
    for (int x = 1; x < w; ++x) {
      Field pe(2, 2, e(x, y)), pz(2, 2, 0.0f), pn(2, 2), ps(2, 2, s0(x, y));
      pz(0, 1) = z0(x - 1, y);
      pz(1, 0) = z0(x, y - 1);
      pz(1, 1) = z0(x, y);
      sfs_iterate(pe, l, pz, pn, ps);
      ASSERT_EQ(std::bit_cast<std::uint32_t>(pn(1, 1)), std::bit_cast<std::uint32_t>(z1(x, y)))
          << x << "," << y;
      ASSERT_EQ(std::bit_cast<std::uint32_t>(ps(1, 1)), std::bit_cast<std::uint32_t>(s(x, y)))
          << x << "," << y;
      const float p = z0(x, y) - z0(x - 1, y), q = z0(x, y) - z0(x, y - 1);
      clamped += 1.0f + p * l.ps + q * l.qs < 0.0f;
    }
  EXPECT_GT(clamped, 10);  // the clamp's lanes are exercised
}

TEST(SfsTsaiShah, ReflectanceClampedAtZero) {
  // Light from behind the plane (1 + p·ps + q·qs < 0 is impossible at p = q = 0, so set up a
  // steep iterate): check R is clamped by comparing one sweep against the hand update.
  const SfsLight l = sfs_light({1, 2.0f, 2.0f, 1.0f});
  Field e(2, 2, 0.3f), z0(2, 2, 0.0f), z1(2, 2), s(2, 2, 0.01f);
  z0(1, 1) = -3.0f;  // p = q = −3 at (1,1): 1 + p·ps + q·qs = −11 < 0
  sfs_iterate(e, l, z0, z1, s);
  const HandPixel want = hand_update(-3, -3, 0.3, 2, 2, -3, 0.01);
  EXPECT_NEAR(z1(1, 1), want.z, 1e-4 * std::abs(want.z));
}

TEST(SfsTsaiShah, RejectsBadParameters) {
  EXPECT_THROW(sfs_tsai_shah(small_image(), {0, 0, 0, 1}), UsageError);
  EXPECT_THROW(sfs_tsai_shah(small_image(), {-2, 0, 0, 1}), UsageError);
  EXPECT_THROW(sfs_tsai_shah(small_image(), {2, 1, 0, 0}), UsageError);
  EXPECT_THROW(sfs_tsai_shah(small_image(), {2, NAN, 0, 1}), UsageError);
}

TEST(SfsTsaiShah, ReusedBuffersGiveTheSameResultAsAFreshCall) {
  // 352x288 (the thesis's patch size), 2 iterations, the form recon calls once per frame with
  // a per-thread workspace. Its speed is a benchmark's business (bench/recon_bench.cpp,
  // sfs_ms; docs/recon.md section 6), not this test's.
  Field e(352, 288);
  for (int y = 0; y < 288; ++y)
    for (int x = 0; x < 352; ++x) e(x, y) = 0.5f + 0.4f * std::sin(0.05f * x) * std::cos(0.07f * y);
  Field z;
  SfsWorkspace ws;
  for (int i = 0; i < 3; ++i) sfs_tsai_shah(e, {2, 0, 0, 1}, z, ws);
  const Field fresh = sfs_tsai_shah(e, {2, 0, 0, 1});
  ASSERT_EQ(z.width(), fresh.width());
  ASSERT_EQ(z.height(), fresh.height());
  for (std::size_t i = 0; i < z.size(); ++i) {
    ASSERT_TRUE(std::isfinite(z.data()[i])) << i;
    ASSERT_EQ(z.data()[i], fresh.data()[i]) << i;
  }
}

// --- Mozart ---------------------------------------------------------------------------------

const std::string kMozart = std::string(WATERCAST_SHARED_DATA) + "/sfs/mozart/";

struct MozartImage {
  std::string file;
  float sx, sy, sz;
};

std::vector<MozartImage> mozart_lights() {
  std::ifstream in(kMozart + "lights.txt");
  std::vector<MozartImage> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    MozartImage m;
    if (ss >> m.file >> m.sx >> m.sy >> m.sz) out.push_back(m);
  }
  return out;
}

// Pearson correlation of a and b over the pixels where mask(x,y) > 0 (all pixels if empty).
double pearson(const Field& a, const Field& b, const Field* mask) {
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (mask && !(mask->data()[i] > 0)) continue;
    const double x = a.data()[i], y = b.data()[i];
    n += 1, sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
  }
  const double cov = sab - sa * sb / n, va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return cov / std::sqrt(va * vb);
}

// The reflectance map of method.md, R(p, q) with p = D(x) − D(x−1), q = D(y) − D(y−1), at
// pixel (x, y) of a depth map D (0 on the first row and column).
Field render_reflectance(const Field& d, double ps, double qs) {
  Field r(d.width(), d.height(), 0.0f);
  const double norm_s = std::sqrt(1 + ps * ps + qs * qs);
  for (int y = 1; y < d.height(); ++y)
    for (int x = 1; x < d.width(); ++x) {
      const double p = d(x, y) - d(x - 1, y), q = d(x, y) - d(x, y - 1);
      r(x, y) =
          float(std::max(0.0, (1 + p * ps + q * qs) / (std::sqrt(1 + p * p + q * q) * norm_s)));
    }
  return r;
}

TEST(SfsTsaiShah, MozartImagesFollowTheReflectanceMapWithZAsDepth) {
  // The sign conventions: rendering the true depth with R(p, q) (light as lights.txt gives
  // it, ps = Sx/Sz along columns, qs = Sy/Sz along rows) reproduces each oblique image on the
  // bust; rendering the negated depth (Z as height instead of depth) clearly does not.
  const Field depth = read_exr(kMozart + "depth.exr").channels.at("Y");
  Field negated = depth;
  for (std::size_t i = 0; i < negated.size(); ++i) negated.data()[i] = -negated.data()[i];
  for (const MozartImage& m : mozart_lights()) {
    if (m.sx == 0 && m.sy == 0) continue;  // frontal: R is even in (p, q)
    const Field e = read_grey_image(kMozart + m.file);
    const double ps = m.sx / m.sz, qs = m.sy / m.sz;
    const double r_depth = pearson(render_reflectance(depth, ps, qs), e, &depth);
    const double r_negated = pearson(render_reflectance(negated, ps, qs), e, &depth);
    std::printf("%s: rendered depth r = %.3f, rendered -depth r = %.3f\n", m.file.c_str(), r_depth,
                r_negated);
    EXPECT_GT(r_depth, 0.94) << m.file;
    EXPECT_GT(r_depth - r_negated, 0.25) << m.file;
  }
}

// The sign, derived (not chosen to fit): Tsai–Shah's first step is a per-pixel Newton step
// about p = q = 0, where df/dZ = −(ps + qs)/|(ps,qs,1)|, so Z¹ = (E − R₀)·|(ps,qs,1)|/(ps + qs)
// is affine in E with slope sign s = sign(ps + qs), and r(Z¹, depth) = s·r(E, depth) exactly.
// On the bust r(E, depth) > 0 (its middle faces the camera and is bright, its steep rim is dark
// and low: a property of the data, asserted), so the correct sign of r(Z, depth) is s: + for
// the frontal light (after the 0.01 rule) and lights 05-07, − for lights 00-04 (ps + qs < 0);
// a sign error in the update (Z + K·f) would flip it. Few iterations keep the sign, because S,
// and with it the gain K, shrinks with every update. The floors below are a little under the
// correlations measured (the table in docs/recon_sfs.md): s·r on the bust and −s·r over all
// pixels (the dark background, depth 0, lies below the bust's rim).
struct Floor {
  int iterations;
  double frontal_bust, frontal_all, oblique_bust, oblique_all;
};
const Floor kFloors[] = {
    {1, 0.44, 0.24, 0.36, 0.22},  {2, 0.41, 0.24, 0.34, 0.21},  {5, 0.42, 0.24, 0.31, 0.19},
    {10, 0.42, 0.24, 0.28, 0.16}, {50, 0.42, 0.23, 0.23, 0.10},
};

TEST(SfsTsaiShah, MozartCorrelatesWithTrueDepth) {
  const ExrImage depth_img = read_exr(kMozart + "depth.exr");
  ASSERT_TRUE(depth_img.channels.count("Y"));
  const Field& depth = depth_img.channels.at("Y");
  const auto lights = mozart_lights();
  ASSERT_EQ(lights.size(), 9u);
  std::printf(
      "| image | light (Sx,Sy,Sz) | ps+qs | iterations | r (bust, depth > 0) | r (all pixels) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const MozartImage& m : lights) {
    const Field e = read_grey_image(kMozart + m.file);
    ASSERT_TRUE(e.same_size(depth));
    // Z¹ = (E − R₀)/((ps + qs)·c): the brightness itself, scaled by 1/(ps + qs).
    const double r_e = pearson(e, depth, &depth);
    std::printf("| %s | brightness E itself | | | %+.3f | %+.3f |\n", m.file.c_str(), r_e,
                pearson(e, depth, nullptr));
    EXPECT_GT(r_e, 0.3) << m.file;
    const SfsLight l = sfs_light({1, m.sx, m.sy, m.sz});
    const bool frontal = m.sx == 0 && m.sy == 0;
    // ps + qs from lights.txt by hand (Sz > 0): the sign of Sx + Sy (0.01 + 0.01 if frontal).
    const double sign = (frontal ? 0.02 : double(m.sx) + double(m.sy)) > 0 ? 1.0 : -1.0;
    EXPECT_EQ(sign, l.ps + l.qs > 0 ? 1.0 : -1.0) << m.file;
    EXPECT_NEAR(pearson(sfs_tsai_shah(e, {1, m.sx, m.sy, m.sz}), depth, &depth), sign * r_e, 1e-4)
        << m.file << ": r(Z1, depth) = sign(ps + qs) r(E, depth) exactly";
    for (const Floor& fl : kFloors) {
      const Field z = sfs_tsai_shah(e, {fl.iterations, m.sx, m.sy, m.sz});
      const double r_bust = pearson(z, depth, &depth), r_all = pearson(z, depth, nullptr);
      std::printf("| %s | %.3f, %.3f, %.3f | %+.3f | %d | %+.3f | %+.3f |\n", m.file.c_str(), m.sx,
                  m.sy, m.sz, l.ps + l.qs, fl.iterations, r_bust, r_all);
      EXPECT_GT(sign * r_bust, frontal ? fl.frontal_bust : fl.oblique_bust)
          << m.file << " " << fl.iterations;
      EXPECT_GT(-sign * r_all, frontal ? fl.frontal_all : fl.oblique_all)
          << m.file << " " << fl.iterations;
    }
  }
}

}  // namespace
}  // namespace wc
