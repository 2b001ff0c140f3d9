// Test scenes for render/*_test.cpp (header-only): a synthetic water patch written into a
// temporary folder (height, velocity and foam given as functions of grid position and frame)
// and a scene JSON around it, loaded with load_scene. The scene's other sections are the
// caller's (JSON merged over the defaults below).
#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "author/render_settings.h"
#include "author/scene.h"
#include "core/patch.h"
#include "core/patch_source.h"
#include "tests/support/temp_dir.h"

namespace wc::test {

// Points the scene's camera from `eye` at `at` (field of view `fov` degrees).
inline void look(Scene& sc, Vec3d eye, Vec3d at, double fov, Vec3d up = {0, 0, 1}) {
  sc.camera.position = eye;
  sc.camera.look_at = at;
  sc.camera.up = up;
  sc.camera.fov_deg = fov;
}

// Photoreal settings for the physics checks: w x h at `spp`, a box pixel filter of radius 0.5
// (each pixel its own samples), no motion blur, caustics `c`.
inline RenderSettings tiny(int w, int h, int spp, Caustics c = Caustics::Off, int max_depth = 8,
                           std::uint64_t seed = 1) {
  RenderSettings rs;
  rs.width = w;
  rs.height = h;
  rs.spp = spp;
  rs.max_depth = max_depth;
  rs.filter = PixelFilter::Box;
  rs.filter_radius = 0.5;
  rs.shutter = 0;
  rs.seed = seed;
  rs.style = "photoreal";
  rs.caustics = c;
  return rs;
}

// Fresnel reflectance of unpolarised light by the textbook form (sines and tangents), in
// double: an independent reference for the renderer's dielectric.
inline double fresnel_reference(double theta_i, double eta) {
  if (theta_i == 0) return std::pow((eta - 1) / (eta + 1), 2);
  const double theta_t = std::asin(std::sin(theta_i) / eta);
  const double rs = std::sin(theta_i - theta_t) / std::sin(theta_i + theta_t);
  const double rp = std::tan(theta_i - theta_t) / std::tan(theta_i + theta_t);
  return 0.5 * (rs * rs + rp * rp);
}

// A square water surface of side `size` centred on the origin, heights amplitude *
// sin(2 pi x / wavelength) * cos(2 pi y / wavelength) on an n x n patch held in memory (one
// frame at 25 fps, height scale 1, subdivision 0); no lights, a black sky, no ground, water of
// index `ior` that neither absorbs nor tints. `name` names the scene (and its file).
inline Scene wavy_water_scene(const std::string& name, double size, double amplitude,
                              double wavelength, int n, double ior) {
  Scene sc;
  sc.file = name + "_test.json";
  sc.name = name;
  sc.fps = 25;
  sc.frames = {1, 1};
  PatchFrame f(n, n);
  const double pi = std::numbers::pi;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double px = size * x / (n - 1), py = size * y / (n - 1);
      f.height(x, y) = float(amplitude * std::sin(2 * pi * px / wavelength) *
                             std::cos(2 * pi * py / wavelength));
    }
  std::vector<PatchFrame> frames;
  frames.push_back(std::move(f));
  sc.surface.source = std::make_shared<MemoryPatchSource>(std::move(frames), 25.0);
  sc.surface.base.size_x = sc.surface.base.size_y = size;
  sc.surface.shape.height_scale = 1;
  sc.surface.shape.fps = 25;
  sc.surface.subdivision = 0;
  sc.lights.clear();
  EnvironmentSettings& e = sc.environment;
  e.sky_zenith = e.sky_horizon = {0, 0, 0};
  e.ground = false;
  e.water_ior = ior;
  e.water_absorption = {0, 0, 0};
  e.water_color = {0, 0, 0};
  return sc;
}

struct PatchSpec {
  int width = 16, height = 12, frames = 3;
  double fps = 10;
  std::function<float(int x, int y, int t)> height_fn = [](int, int, int) { return 0.f; };
  std::function<float(int x, int y, int t)> u_fn = [](int, int, int) { return 0.f; };
  std::function<float(int x, int y, int t)> v_fn = [](int, int, int) { return 0.f; };
  std::function<float(int x, int y, int t)> foam_fn = [](int, int, int) { return 0.f; };
};

inline void write_test_patch(const std::filesystem::path& dir, const PatchSpec& s) {
  std::filesystem::create_directories(dir);
  PatchInfo info;
  info.width = s.width, info.height = s.height, info.frames = s.frames, info.fps = s.fps;
  info.method = "synthetic";
  info.ed_per_frame.assign(std::size_t(s.frames), 0.0);
  for (int t = 1; t <= s.frames; ++t) {
    PatchFrame f(s.width, s.height);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        f.height(x, y) = s.height_fn(x, y, t);
        f.sfs(x, y) = f.height(x, y);
        f.u(x, y) = s.u_fn(x, y, t);
        f.v(x, y) = s.v_fn(x, y, t);
        f.foam(x, y) = s.foam_fn(x, y, t);
      }
    write_patch_frame(patch_frame_path(dir, t), f);
  }
  write_json_file(dir / "patch.json", patch_info_to_json(info));
}

// A scene in `tmp` over a patch written from `patch`: the surface a rectangle of `size` world
// units centred at the origin (rest level z = 0), subdivision 0; `extra` merged on top (camera,
// lights, environment, render, set, objects...).
inline Scene make_test_scene(const test_support::TempDir& tmp, const PatchSpec& patch,
                             const Json& extra = Json::object(), double size = 4.0) {
  write_test_patch(tmp.path / "p", patch);
  Json j = {{"sources", {{"w", "p"}}},
            {"surface",
             {{"source", "w"},
              {"base", {{"type", "rectangle"}, {"size", Json::array({size, size})}}},
              {"height_scale", 1.0},
              {"subdivision", 0},
              {"foam", {{"from_patch", true}}}}}};
  j.merge_patch(extra);
  write_json_file(tmp.path / "scene.json", j);
  return load_scene(tmp.path / "scene.json");
}

}  // namespace wc::test
