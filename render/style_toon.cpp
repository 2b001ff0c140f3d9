// toon: cel shading (primary hit, display referred). Each surface has its flat material
// colour (the hit's albedo; water kToonWater mixed with foam_color by the foam opacity) times
// one of three bands of N·L from the key light (style_key_light.h; in its shadow: the lowest
// band); the sun's reflection on water is a hard white highlight (Blinn–Phong N·H above
// kHighlightCos); the sky is flat kToonSky. post_process draws 1-pixel ink outlines from a
// G-buffer of 3x3 rays a pixel at fixed offsets (traced once more): silhouettes where its distance
// jumps by more than kDepthJump of the nearer distance beyond what the nearer pixel's tangent plane
// predicts (or a hit meets the sky), creases where neighbouring normals part by more than
// kCreaseDeg; the nearer pixel of the pair takes the ink.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/parallel.h"
#include "render/bsdf.h"
#include "render/camera.h"
#include "render/direct_light.h"
#include "render/film.h"
#include "render/geometry.h"
#include "render/style.h"
#include "render/style_key_light.h"

namespace wc {

namespace {
constexpr float kBandLevel[3] = {0.3f, 0.6f, 1.f};  // shadow/back, N·L < kBandSplit, above
constexpr float kBandSplit = 0.5f;
constexpr float kHighlightCos = 0.995f;
constexpr float kDepthJump = 0.08f;
constexpr float kCreaseDeg = 35.f;
const Rgb kToonWater{0.12f, 0.38f, 0.62f};
const Rgb kToonSky{0.78f, 0.87f, 0.96f};
const Rgb kInk{0.03f, 0.03f, 0.05f};

Rgb clamp01(const Rgb& c) {
  return {std::clamp(c.x, 0.f, 1.f), std::clamp(c.y, 0.f, 1.f), std::clamp(c.z, 0.f, 1.f)};
}

class Toon final : public Style {
 public:
  StyleKind kind() const override { return StyleKind::PrimaryHit; }
  bool display_referred() const override { return true; }

  Rgb shade(const ShadeContext& ctx, const Ray& ray, const SurfaceHit& hit,
            Sampler&) const override {
    if (!hit.valid) return kToonSky;
    const bool water = hit.kind == SurfaceKind::Water;
    Vec3f n = hit.sp.n;
    if (dot(n, ray.d) > 0) n = -n;  // the side the camera sees
    const Rgb albedo =
        water ? kToonWater * (1.f - hit.foam) + ctx.world.foam().albedo(hit.sp) * hit.foam
              : hit.material->albedo(hit.sp);
    const KeyLight key = key_light(ctx.lights, hit.sp.p);
    const float ndl = dot(n, key.wi);
    bool lit = ndl > 0.f;
    if (lit) {
      Ray shadow{offset_origin(hit.sp, key.wi), key.wi, ray.time, key.distance};
      lit = !ctx.world.occluded(shadow);
    }
    if (lit && water && hit.foam < 0.5f) {
      const Vec3f h = normalize(key.wi - ray.d);
      if (dot(n, h) > kHighlightCos) return {1, 1, 1};
    }
    const float level = !lit ? kBandLevel[0] : ndl < kBandSplit ? kBandLevel[1] : kBandLevel[2];
    return clamp01(albedo * level);
  }

  void post_process(const ShadeContext& ctx, Film& film) const override {
    const int w = film.width(), h = film.height();
    const float crease = std::cos(kCreaseDeg * kPi / 180.f);
    // The outlines' own G-buffer, traced once more: per pixel kSub x kSub rays at fixed
    // offsets in the pixel, the nearest hit's distance (and which of the rays it was) and the
    // hits' mean normal. The film's Z is the nearest of the pixel's jittered, filter-spread
    // samples: on a plane seen at a grazing angle (the bed towards the horizon at low
    // resolution) where that sample falls varies from pixel to pixel by a good part of a
    // pixel's depth range, which read as silhouettes (stray ink dots). With the same offsets in
    // every pixel a plane gives neighbours whose nearest rays agree exactly.
    constexpr int kSub = 3;
    auto sub_ray = [&](std::size_t k, int i) {
      const float o[kSub] = {1.f / 6, 0.5f, 5.f / 6};
      return ctx.camera.generate(float(k % std::size_t(w)) + o[i % kSub],
                                 float(k / std::size_t(w)) + o[i / kSub], {0.5f, 0.5f}, 0.5f);
    };
    std::vector<float> z(film.z.size(), kNoHitZ);
    std::vector<signed char> nearest(film.z.size(), 0);
    std::vector<Vec3f> nrm(film.z.size());
    parallel_for(0, h, [&](int y0, int y1) {
      for (std::size_t k = std::size_t(y0) * std::size_t(w); k < std::size_t(y1) * std::size_t(w);
           ++k) {
        Vec3f sum;
        for (int i = 0; i < kSub * kSub; ++i) {
          const Ray r = sub_ray(k, i);
          const SurfaceHit hit = ctx.world.intersect(r);
          if (!hit.valid) continue;
          sum += dot(hit.sp.n, r.d) > 0 ? -hit.sp.n : hit.sp.n;  // the side the camera sees
          if (hit.distance < z[k]) z[k] = hit.distance, nearest[k] = static_cast<signed char>(i);
        }
        nrm[k] = normalize(sum, Vec3f{0, 0, 0});
      }
    });
    std::vector<char> ink(film.beauty.size(), 0);
    // The distance q's nearest ray would have on p's tangent plane (through p's nearest hit): a
    // depth jump counts only against it, so a plane seen at a grazing angle is no silhouette.
    auto plane_distance = [&](std::size_t p, std::size_t q) {
      const Ray rp = sub_ray(p, nearest[p]), rq = sub_ray(q, nearest[q]);
      const Vec3f P = rp.o + rp.d * z[p];
      const float dn = dot(rq.d, nrm[p]);
      return std::fabs(dn) > 1e-6f ? dot(P - rq.o, nrm[p]) / dn : z[q];
    };
    auto edge = [&](std::size_t p, std::size_t q) {  // marks the nearer of p, q on an edge
      const float zp = z[p], zq = z[q];
      const bool hp = zp < kNoHitZ, hq = zq < kNoHitZ;
      if (!hp && !hq) return;
      bool e = hp != hq;
      if (!e) {
        const std::size_t n = zp <= zq ? p : q, f = n == p ? q : p;
        e = std::fabs(z[f] - plane_distance(n, f)) > kDepthJump * z[n] ||
            dot(nrm[p], nrm[q]) < crease;
      }
      if (e) ink[zp <= zq ? p : q] = 1;
    };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (x + 1 < w) edge(film.index(x, y), film.index(x + 1, y));
        if (y + 1 < h) edge(film.index(x, y), film.index(x, y + 1));
      }
    for (std::size_t k = 0; k < ink.size(); ++k)
      if (ink[k]) film.beauty[k] = kInk;
  }
};
}  // namespace

std::unique_ptr<Style> make_style_toon() {
  return std::make_unique<Toon>();
}

}  // namespace wc
