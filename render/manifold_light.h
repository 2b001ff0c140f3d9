// Caustics "manifold" (docs/rendering.md "Caustics"): next-event estimation from a diffuse
// point below the water to the sun and to point lights through one refraction at the water's
// surface, the refraction point found by specular manifold solving (render/manifold_solver.h)
// on the surface's own grid coordinates (render/manifold_surface.h).
//
// Per vertex and compact light: the light sampled once (the sun's cone: its direction is the
// constraint's target); a seed ray from x along the flat-water refraction of the light's
// direction (the straight line to a point light) finds the seed g0 where it meets the surface;
//  - deterministic part: Newton from g0; its solution s0, if it is a refraction, counted with
//    weight 1;
//  - random part (the other caustic folds, without bias), taken with probability 1/4 and then
//    weighted by 4 (the vertex's light-choice number decides and seeds it): one seed drawn
//    uniformly from a
//    disc about g0 whose radius bounds where any solution can lie (from the frame's steepest
//    normal and the surface's highest point above x); where it converges to a solution s1
//    other than s0, s1 is counted with weight K, the number of further seeds drawn from the
//    same disc until one converges to s1 again (SMS's unbiased Bernoulli-trial estimate of
//    1 / p(s1); E[K] = 1 / p(s1)), cut at 1000 trials (counted as 0: a bias where a solution is
//    found by fewer than 1 in 1000 seeds).
// So E = f(s0) + sum over s != s0 of p(s) f(s) / p(s) = the sum over every solution.
// A solution contributes f * L T G exp(-sigma |x - p|) with L the sun's radiance over its pdf
// (or a point's intensity), T = 1 - F at the surface (air side), G the chain's generalised
// geometry term; both segments (x - p, p - light) are checked for occlusion (the water itself
// included: one refraction only). Beyond the footprint, where the seed ray leaves through the
// body's flat continuation, the connection is solved on that plane (one solution).
// Light reached by BSDF sampling through the water after a diffuse vertex is not counted
// (counts_light_through_water() false, as in "off").
// Above the water (a diffuse vertex in the air, not on the water): every light as "off", and
// each compact light also through one reflection off the air side of a water surface that is
// a grid: the same solver with eta = 1 (h = w_x + w_l parallel to n), seeded by the ray
// towards the light's mirror image in the flat water (the sun's centre's: a choice by x
// alone), its contribution f L F (1 - foam) G (Fresnel's reflectance, no absorption), both
// segments checked; the random part taken at every such connection (weight K). A
// BSDF-sampled path from such a vertex that reflects once off such a surface and escapes
// leaves out the lights next-event estimation connected through that surface
// (reflection_connected_lights: the same mirror ray), and counts the others. The sky and HDRI, and surfaces that are no grid (discs), are
// sampled as in "off".
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>

#include "render/direct_light.h"

namespace wc {

// What the solver did, summed over every connection since the light was made (bench/).
struct ManifoldStats {
  std::uint64_t connections = 0;  // (vertex, compact light) pairs with a seed on the surface
  std::uint64_t solves = 0;       // Newton solves (deterministic, random, trials)
  std::uint64_t converged = 0;    // of them, converged to a refraction
  std::uint64_t iterations = 0;   // Newton steps over every solve
  std::uint64_t solutions = 0;    // solutions counted (s0, and s1 != s0)
  std::uint64_t trials = 0;       // Bernoulli trials
  std::uint64_t capped = 0;       // Bernoulli estimates cut at kMaxTrials
  std::uint64_t first = 0;        // of the solves, those from the deterministic seed g0
  std::uint64_t first_converged = 0;
};

std::unique_ptr<DirectLight> make_manifold_light(const World& world, const LightSet& lights,
                                                 const WaterOptics& water);

// The statistics of a light made by make_manifold_light (all zero for any other): of its
// refraction connections (below the water), and of its reflection connections (above it).
ManifoldStats manifold_stats(const DirectLight& d);
ManifoldStats manifold_reflection_stats(const DirectLight& d);

}  // namespace wc
